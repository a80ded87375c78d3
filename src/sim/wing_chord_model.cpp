#include "sim/wing_chord_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/params.h"

namespace hongsim {
namespace {

using tinyxml2::XMLElement;

XMLElement* require(mjcf::Document& doc, const char* tag, const std::string& name, const std::string& where) {
  XMLElement* e = doc.find(tag, name);
  if (!e) throw std::runtime_error(where + "no <" + tag + " name=\"" + name + "\"> in the MJCF");
  return e;
}

std::vector<double> vec3(XMLElement* e, const char* attr, const std::string& where) {
  const char* t = e->Attribute(attr);
  std::vector<double> v = t ? mjcf::parse_numbers(t) : std::vector<double>{0, 0, 0};
  if (v.size() != 3) throw std::runtime_error(where + e->Attribute("name") + ": " + attr + " needs 3 numbers");
  return v;
}

double mass_of(XMLElement* geom, const std::string& where) {
  const char* t = geom->Attribute("mass");
  if (!t) throw std::runtime_error(where + "geom " + geom->Attribute("name") + " needs an explicit mass");
  return std::atof(t);
}

void shift_z(XMLElement* e, double dz, const std::string& where) {
  std::vector<double> p = vec3(e, "pos", where);
  p[2] += dz;
  e->SetAttribute("pos", mjcf::numbers(p).c_str());
}

}  // namespace

double geometric_wing_chord(const mjModel* m) {
  const int g = mj_name2id(m, mjOBJ_GEOM, "main_wing");
  return g < 0 ? std::numeric_limits<double>::quiet_NaN() : 2 * m->geom_size[3 * g + 2];
}

bool wants_wing_chord_variant(const mjModel* m) {
  const double geom = geometric_wing_chord(m);
  return !std::isnan(geom) && has_param(m, "wing_aero.wing.chord") && std::fabs(param(m, "wing_aero.wing.chord") - geom) > 1e-9;
}

void set_wing_chord(mjcf::Document& doc, const mjModel* m, const std::string& where) {
  const double chord = param(m, "wing_aero.wing.chord"), old_chord = geometric_wing_chord(m);
  if (std::isnan(old_chord)) throw std::runtime_error(where + "the model has no main_wing geom");
  const double dc = chord - old_chord;

  XMLElement* wing = require(doc, "geom", "main_wing", where);
  std::vector<double> size = vec3(wing, "size", where);
  size[2] = 0.5 * chord;
  wing->SetAttribute("size", mjcf::numbers(size).c_str());
  shift_z(wing, 0.5 * dc, where);  // the leading edge stays
  double moment = mass_of(wing, where) * 0.5 * dc;  // first moment of mass along z that moved

  for (int i = 1; i <= 2; ++i) {
    const std::string elevon = "elevon" + std::to_string(i), servo = "servo" + std::to_string(i);
    shift_z(require(doc, "body", elevon, where), dc, where);
    moment += m->body_subtreemass[mj_name2id(m, mjOBJ_BODY, elevon.c_str())] * dc;
    XMLElement* s = require(doc, "geom", servo, where);
    shift_z(s, dc, where);
    moment += mass_of(s, where) * dc;
  }
  XMLElement* battery = require(doc, "geom", "battery", where);
  shift_z(battery, -moment / mass_of(battery, where), where);

  doc.set_numeric("wing_aero.wing.chord", {chord});
  for (const char* surface : {"wing", "elevon"}) {
    const std::string ar = std::string("wing_aero.") + surface + ".aspect_ratio";
    doc.set_numeric(ar, {param(m, ar) * old_chord / chord});
  }
}

double geometric_elevon_chord(const mjModel* m) {
  const int g = mj_name2id(m, mjOBJ_GEOM, "elevon1_geom");
  return g < 0 ? std::numeric_limits<double>::quiet_NaN() : 2 * m->geom_size[3 * g + 2];
}

bool wants_elevon_chord_variant(const mjModel* m) {
  const double geom = geometric_elevon_chord(m);
  return !std::isnan(geom) && has_param(m, "wing_aero.elevon.chord") &&
         std::fabs(param(m, "wing_aero.elevon.chord") - geom) > 1e-9;
}

void set_elevon_chord(mjcf::Document& doc, const mjModel* m, const std::string& where) {
  const double chord = param(m, "wing_aero.elevon.chord"), old_chord = geometric_elevon_chord(m);
  if (std::isnan(old_chord)) throw std::runtime_error(where + "the model has no elevon1_geom");
  double moment = 0;  // first moment of mass along z that moved or was removed
  for (int i = 1; i <= 2; ++i) {
    const std::string name = "elevon" + std::to_string(i);
    XMLElement* g = require(doc, "geom", name + "_geom", where);
    const std::vector<double> old_pos = vec3(g, "pos", where);
    std::vector<double> size = vec3(g, "size", where), pos = old_pos;
    size[2] = 0.5 * chord;
    pos[2] = 0.5 * chord;  // the hinge line (the body origin) stays the leading edge
    g->SetAttribute("size", mjcf::numbers(size).c_str());
    g->SetAttribute("pos", mjcf::numbers(pos).c_str());
    const double old_mass = mass_of(g, where), mass = old_mass * chord / old_chord;
    g->SetAttribute("mass", mjcf::number(mass).c_str());
    const double z_body = m->body_pos[3 * mj_name2id(m, mjOBJ_BODY, name.c_str()) + 2];
    moment += mass * (z_body + pos[2]) - old_mass * (z_body + old_pos[2]);
  }
  // The pack keeps the balance; the aircraft is lighter by what was cut off.
  XMLElement* battery = require(doc, "geom", "battery", where);
  shift_z(battery, -moment / mass_of(battery, where), where);
  doc.set_numeric("wing_aero.elevon.chord", {chord});
}

bool wants_planform_variant(const mjModel* m) { return wants_wing_chord_variant(m) || wants_elevon_chord_variant(m); }

std::vector<std::string> set_planform(mjcf::Document& doc, const mjModel* m, const std::string& where) {
  std::vector<std::string> what;
  if (wants_wing_chord_variant(m)) {
    set_wing_chord(doc, m, where + "wing_chord model: ");
    what.push_back("main wing chord " + mjcf::number(param(m, "wing_aero.wing.chord")) + " m");
  }
  if (wants_elevon_chord_variant(m)) {
    set_elevon_chord(doc, m, where + "elevon chord model: ");
    what.push_back("elevon chord " + mjcf::number(param(m, "wing_aero.elevon.chord")) + " m");
  }
  return what;
}

}  // namespace hongsim
