#include "sim/quasi_steady_model.h"

#include <functional>
#include <set>
#include <stdexcept>
#include <vector>

#include "physics/rotor_geometry.h"
#include "sim/mjcf_document.h"
#include "sim/params.h"

namespace hongsim {
namespace {

using tinyxml2::XMLElement;
using mjcf::numbers;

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

}  // namespace

std::string quasi_steady_mjcf(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                              double timestep_s, const MjcfEdit& edit) {
  const std::string where = mjcf.string() + ": quasi_steady model: ";
  ModelPtr full = load_model(mjcf);
  const mjModel* m = full.get();
  DataPtr data(mj_makeData(m));
  mj_forward(m, data.get());
  const std::vector<RotorRef> rotors = find_rotors(m);
  if (rotors.empty()) throw std::runtime_error(where + "no rotor1_hub");
  const double radius = has_param(m, "blade_element.tip_radius") ? param(m, "blade_element.tip_radius") : 0.1;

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
    }
    hubs.push_back({mj_id2name(m, mjOBJ_BODY, r.hub_body), lump(m, data.get(), r)});
  }
  for (int b = 1; b < m->nbody; ++b)
    if (const char* parent = mj_id2name(m, mjOBJ_BODY, m->body_parentid[b]); parent && removed.count(parent))
      throw std::runtime_error(where + "a blade carries a body of its own");

  mjcf::Document doc(mjcf);
  if (edit) edit(doc);

  // Blades, and every element that names a removed body or joint (sensors, exclusions,
  // equalities, actuators).
  static const char* const kRefs[] = {"joint", "joint1", "joint2", "body", "body1", "body2", "objname"};
  int blades_removed = 0;
  doc.for_each_element([&](XMLElement* e) {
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
  doc.for_each_element([&](XMLElement* e) {
    if (std::string(e->Name()) != "body" || !e->Attribute("name")) return false;
    for (const auto& [hub, in] : hubs) {
      if (hub != e->Attribute("name")) continue;
      ++hubs_found;
      if (XMLElement* old = e->FirstChildElement("inertial")) e->DeleteChild(old);
      XMLElement* inertial = doc.xml().NewElement("inertial");
      inertial->SetAttribute("pos", numbers({in.pos[0], in.pos[1], in.pos[2]}).c_str());
      inertial->SetAttribute("mass", mjcf::number(in.mass).c_str());
      inertial->SetAttribute("fullinertia", numbers(std::vector<double>(in.inertia, in.inertia + 6)).c_str());
      e->InsertFirstChild(inertial);
      e->InsertFirstChild(doc.xml().NewComment(" quasi_steady: hub and blades as one rigid body (at zero hinge angles) "));
      // For the videos: a translucent disc where the blades were (visual only; the inertial
      // above makes its mass irrelevant).
      XMLElement* disc = doc.xml().NewElement("geom");
      disc->SetAttribute("type", "cylinder");
      disc->SetAttribute("size", numbers({radius, 0.001}).c_str());
      disc->SetAttribute("contype", "0");
      disc->SetAttribute("conaffinity", "0");
      disc->SetAttribute("group", "1");
      disc->SetAttribute("mass", "0");
      disc->SetAttribute("rgba", "0.6 0.6 0.65 0.2");
      e->InsertEndChild(disc);
    }
    return false;
  });
  if (hubs_found != static_cast<int>(hubs.size())) throw std::runtime_error(where + "hub bodies not found in the MJCF");

  // Keyframes lose the removed joints' entries.
  auto drop = [&](const std::vector<bool>& gone, const char* what) {
    return [&gone, what, &where](const std::vector<double>& v) {
      if (v.size() != gone.size()) throw std::runtime_error(where + "a keyframe's " + what + " has the wrong size");
      std::vector<double> kept;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!gone[i]) kept.push_back(v[i]);
      return kept;
    };
  };
  using Edit = std::function<std::vector<double>(const std::vector<double>&)>;
  doc.edit_keyframes(Edit(drop(drop_qpos, "qpos")), Edit(drop(drop_dof, "qvel")));
  doc.set_timestep(timestep_s);
  for (const auto& [name, values] : params.numerics()) doc.set_numeric(name, values);
  doc.add_comment("Generated by hongsim (sim/quasi_steady_model.h) from " + mjcf.string() +
                  ": the quasi_steady rotor, blades lumped into the hubs, calibrated from a hongsim stand result. "
                  "Do not edit.");
  return doc.text();
}

ModelPtr load_quasi_steady_model(const std::filesystem::path& mjcf, const QuasiSteadyRotorParams& params,
                                 double timestep_s, const MjcfEdit& edit) {
  return mjcf::load_generated(quasi_steady_mjcf(mjcf, params, timestep_s, edit), mjcf.string() + ": quasi_steady model");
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
