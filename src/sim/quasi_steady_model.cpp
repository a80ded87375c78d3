#include "sim/quasi_steady_model.h"

#include <tinyxml2.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/read_file.h"
#include "physics/rotor_geometry.h"

namespace hongsim {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string numbers(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " ") + number(x);
  return out;
}

// The hub with its blades as one rigid body, in the hub's frame.
struct LumpedInertial { double mass, pos[3], inertia[6]; };  // fullinertia: xx yy zz xy xz yz

LumpedInertial lump(const mjModel* m, const mjData* d, const RotorRef& r) {
  const int bodies[3] = {r.hub_body, r.blades[0].body, r.blades[1].body};
  double mass = 0, com[3] = {0, 0, 0};
  for (int b : bodies) {
    mass += m->body_mass[b];
    mju_addToScl3(com, d->xipos + 3 * b, m->body_mass[b]);
  }
  mju_scl3(com, com, 1 / mass);
  double I_W[9] = {0};
  for (int b : bodies) {
    const double* R = d->ximat + 9 * b;
    const double* I = m->body_inertia + 3 * b;
    double r_W[3];
    mju_sub3(r_W, d->xipos + 3 * b, com);
    const double r2 = mju_dot3(r_W, r_W);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        double v = 0;
        for (int k = 0; k < 3; ++k) v += R[3 * i + k] * I[k] * R[3 * j + k];
        I_W[3 * i + j] += v + m->body_mass[b] * ((i == j ? r2 : 0) - r_W[i] * r_W[j]);
      }
  }
  const double* R_h = d->xmat + 9 * r.hub_body;  // hub frame in the world
  double rel[3], I_H[9];
  mju_sub3(rel, com, d->xpos + 3 * r.hub_body);
  LumpedInertial out{mass, {0, 0, 0}, {0}};
  mju_mulMatTVec(out.pos, R_h, rel, 3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double v = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) v += R_h[3 * a + i] * I_W[3 * a + b] * R_h[3 * b + j];
      I_H[3 * i + j] = v;
    }
  const double full[6] = {I_H[0], I_H[4], I_H[8], I_H[1], I_H[2], I_H[5]};
  for (int k = 0; k < 6; ++k) out.inertia[k] = full[k];
  return out;
}

void load_xml(XMLDocument& doc, const std::filesystem::path& file) {
  const std::string text = io::read_file(file);
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(file.string() + ": XML error: " + doc.ErrorStr());
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "mujoco")
    throw std::runtime_error(file.string() + ": not an MJCF file (no <mujoco> root)");
}

// Replaces every <include file=...> below `parent` by the included file's children, as
// MuJoCo's parser does (paths relative to the main file's directory).
void inline_includes(XMLDocument& doc, XMLNode* parent, const std::filesystem::path& dir, int depth) {
  if (depth > 16) throw std::runtime_error("MJCF includes nested deeper than 16");
  for (XMLNode* node = parent->FirstChild(); node;) {
    XMLElement* e = node->ToElement();
    if (e && std::string(e->Name()) == "include") {
      const char* file = e->Attribute("file");
      if (!file) throw std::runtime_error("<include> without file");
      XMLDocument inc;
      load_xml(inc, dir / file);
      XMLNode* last = node;
      for (const XMLNode* c = inc.RootElement()->FirstChild(); c; c = c->NextSibling())
        last = parent->InsertAfterChild(last, c->DeepClone(&doc));
      XMLNode* next = node->NextSibling();  // the first inlined node: included files may include more
      parent->DeleteChild(node);
      node = next;
      continue;
    }
    if (e) {
      if (e->Attribute("file"))
        throw std::runtime_error("<" + std::string(e->Name()) + " file=...>: models with asset files are not supported");
      inline_includes(doc, e, dir, depth + 1);
    }
    node = node->NextSibling();
  }
}

template <typename F>
void for_each_element(XMLElement* e, const F& f) {
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (!f(c)) for_each_element(c, f);  // f returns true when it deleted c
    c = next;
  }
}

std::vector<double> parse_numbers(const char* text) {
  std::istringstream is(text);
  std::vector<double> v;
  double x;
  while (is >> x) v.push_back(x);
  return v;
}

}  // namespace

std::string quasi_steady_mjcf(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                              double timestep_s) {
  const std::string where = mjcf.string() + ": quasi_steady model: ";
  ModelPtr full = load_model(mjcf);
  const mjModel* m = full.get();
  DataPtr data(mj_makeData(m));
  mj_forward(m, data.get());
  const std::vector<RotorRef> rotors = find_rotors(m);
  if (rotors.empty()) throw std::runtime_error(where + "no rotor1_hub");

  std::set<std::string> removed;      // names of bodies and joints that go
  std::vector<bool> drop_qpos(m->nq, false), drop_dof(m->nv, false);
  std::vector<std::pair<std::string, LumpedInertial>> hubs;
  for (const RotorRef& r : rotors) {
    if (!r.has_blades) throw std::runtime_error(where + "rotor" + std::to_string(r.index) + " has no blades");
    for (const BladeRef& b : r.blades) {
      removed.insert(mj_id2name(m, mjOBJ_BODY, b.body));
      for (int j = m->body_jntadr[b.body]; j < m->body_jntadr[b.body] + m->body_jntnum[b.body]; ++j) {
        if (const char* name = mj_id2name(m, mjOBJ_JOINT, j)) removed.insert(name);
        drop_qpos[m->jnt_qposadr[j]] = true;
        drop_dof[m->jnt_dofadr[j]] = true;
      }
      for (int g = m->body_geomadr[b.body]; g >= 0 && g < m->body_geomadr[b.body] + m->body_geomnum[b.body]; ++g)
        if (const char* name = mj_id2name(m, mjOBJ_GEOM, g)) removed.insert(name);
      if (m->body_jntnum[b.body] != 1 || m->jnt_type[m->body_jntadr[b.body]] != mjJNT_HINGE)
        throw std::runtime_error(where + "a blade must carry exactly one hinge");
    }
    hubs.push_back({mj_id2name(m, mjOBJ_BODY, r.hub_body), lump(m, data.get(), r)});
  }
  for (int b = 1; b < m->nbody; ++b)
    if (const char* parent = mj_id2name(m, mjOBJ_BODY, m->body_parentid[b]); parent && removed.count(parent))
      throw std::runtime_error(where + "a blade carries a body of its own");

  XMLDocument doc;
  load_xml(doc, mjcf);
  XMLElement* root = doc.RootElement();
  inline_includes(doc, root, mjcf.parent_path(), 0);

  // Blades, and every element that names a removed body or joint (sensors, exclusions,
  // equalities, actuators).
  static const char* const kRefs[] = {"joint", "joint1", "joint2", "body", "body1", "body2", "objname"};
  int blades_removed = 0;
  for_each_element(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    const char* name = e->Attribute("name");
    bool drop = tag == "body" && name && removed.count(name);
    if (drop) ++blades_removed;
    for (const char* attr : kRefs)
      if (tag != "body" && e->Attribute(attr) && removed.count(e->Attribute(attr))) drop = true;
    if (drop) e->Parent()->DeleteChild(e);
    return drop;
  });
  if (blades_removed != 2 * static_cast<int>(rotors.size()))
    throw std::runtime_error(where + "found " + std::to_string(blades_removed) + " blade bodies in the MJCF, expected " +
                             std::to_string(2 * rotors.size()));

  // The hubs carry their blades' mass and inertia.
  int hubs_found = 0;
  for_each_element(root, [&](XMLElement* e) {
    if (std::string(e->Name()) != "body" || !e->Attribute("name")) return false;
    for (const auto& [hub, in] : hubs) {
      if (hub != e->Attribute("name")) continue;
      ++hubs_found;
      if (XMLElement* old = e->FirstChildElement("inertial")) e->DeleteChild(old);
      XMLElement* inertial = doc.NewElement("inertial");
      inertial->SetAttribute("pos", numbers({in.pos[0], in.pos[1], in.pos[2]}).c_str());
      inertial->SetAttribute("mass", number(in.mass).c_str());
      inertial->SetAttribute("fullinertia", numbers(std::vector<double>(in.inertia, in.inertia + 6)).c_str());
      e->InsertFirstChild(inertial);
      e->InsertFirstChild(doc.NewComment(" quasi_steady: hub and blades as one rigid body (at zero hinge angles) "));
    }
    return false;
  });
  if (hubs_found != static_cast<int>(hubs.size())) throw std::runtime_error(where + "hub bodies not found in the MJCF");

  // Keyframes lose the removed joints' entries.
  for_each_element(root, [&](XMLElement* e) {
    if (std::string(e->Name()) != "key") return false;
    for (const auto& [attr, drop] : {std::pair{"qpos", &drop_qpos}, std::pair{"qvel", &drop_dof}}) {
      const char* text = e->Attribute(attr);
      if (!text) continue;
      const std::vector<double> v = parse_numbers(text);
      if (v.size() != drop->size()) throw std::runtime_error(where + "keyframe " + attr + " has the wrong size");
      std::vector<double> kept;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!(*drop)[i]) kept.push_back(v[i]);
      e->SetAttribute(attr, numbers(kept).c_str());
    }
    return false;
  });

  // The larger step, on every <option> (MuJoCo merges them in order).
  bool have_option = false;
  for (XMLElement* o = root->FirstChildElement("option"); o; o = o->NextSiblingElement("option")) {
    o->SetAttribute("timestep", number(timestep_s).c_str());
    have_option = true;
  }
  if (!have_option) root->InsertFirstChild(doc.NewElement("option"))->ToElement()->SetAttribute("timestep", number(timestep_s).c_str());

  // The calibration, replacing any an earlier generation left.
  XMLElement* custom = root->FirstChildElement("custom");
  if (!custom) custom = root->InsertEndChild(doc.NewElement("custom"))->ToElement();
  for_each_element(root, [&](XMLElement* e) {
    const char* name = e->Attribute("name");
    const bool drop = std::string(e->Name()) == "numeric" && name && std::string(name).rfind("quasi_steady_rotor.", 0) == 0;
    if (drop) e->Parent()->DeleteChild(e);
    return drop;
  });
  custom->InsertEndChild(doc.NewComment(" quasi_steady_rotor: calibrated from a hongsim stand result "));
  for (const auto& [name, values] : params.numerics()) {
    XMLElement* n = custom->InsertEndChild(doc.NewElement("numeric"))->ToElement();
    n->SetAttribute("name", name.c_str());
    n->SetAttribute("data", numbers(values).c_str());
  }
  root->InsertFirstChild(doc.NewComment((" Generated by hongsim (sim/quasi_steady_model.h) from " + mjcf.string() +
                                         ": the quasi_steady rotor, blades lumped into the hubs. Do not edit. ").c_str()));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

ModelPtr load_quasi_steady_model(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                                 double timestep_s) {
  const std::string text = quasi_steady_mjcf(mjcf, params, timestep_s);
  // mj_loadXML reads files only: a private temporary one, removed at once.
  static std::atomic<int> counter{0};
  const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                    ("hongsim_quasi_steady_" + std::to_string(getpid()) + "_" +
                                     std::to_string(counter++) + ".xml");
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot write the quasi_steady model");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !written) throw std::runtime_error(tmp.string() + ": cannot write the quasi_steady model");
  try {
    ModelPtr model = load_model(tmp);
    std::filesystem::remove(tmp);
    return model;
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(mjcf.string() + ": quasi_steady model: " + e.what());
  }
}

QuasiSteadyRotorParams quasi_steady_params_from_stand(const nlohmann::json& stand, const std::string& where) {
  if (!stand.is_object() || !stand.contains("quasi_steady") || !stand["quasi_steady"].contains("params"))
    throw std::runtime_error(where + ": no quasi_steady calibration (a stand.json of hongsim stand, from this version)");
  const nlohmann::json& params = stand["quasi_steady"]["params"];
  try {
    return QuasiSteadyRotorParams::from_numerics([&](const std::string& name) {
      if (!params.contains(name) || !params[name].is_array())
        throw std::runtime_error("quasi_steady.params." + name + " is missing");
      std::vector<double> v;
      for (const auto& x : params[name]) {
        if (!x.is_number()) throw std::runtime_error("quasi_steady.params." + name + " is not a list of numbers");
        v.push_back(x.get<double>());
      }
      return v;
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(where + ": " + e.what());
  }
}

nlohmann::json quasi_steady_params_json(const QuasiSteadyRotorParams& params) {
  nlohmann::json out = nlohmann::json::object();
  const std::string prefix = "quasi_steady_rotor.";
  for (const auto& [name, values] : params.numerics())
    if (name != prefix + "enabled") out[name.substr(prefix.size())] = values;
  return out;
}

std::filesystem::path bundled_stand_result() { return bundled_model("stand.json"); }

}  // namespace hongsim
