// The two bundled models: both load, every rotor in both is the same propulsion unit
// (rotor.xml's classes, written out per model because MJCF can include a file only once),
// the airframe has the paper's mass, only the landing gear touches the world, and the
// rotors counter-rotate.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180;

std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

struct LoadedModel {
  std::string label;
  ModelPtr model;
};

std::vector<LoadedModel> both_models() {
  std::vector<LoadedModel> out;
  out.push_back({"test_stand", load_model(bundled_model("test_stand.xml"))});
  out.push_back({"hong_he", load_model(bundled_model("hong_he.xml"))});
  return out;
}

// Values compiled from the same MJCF text by the same compiler: identical up to the
// compiler's own rounding of body frames (quaternion normalisation, inertia
// diagonalisation), far below 1e-12 in these units.
constexpr double kSame = 1e-12;

void expect_same_array(const double* a, const double* b, int n, const std::string& what) {
  for (int i = 0; i < n; ++i) EXPECT_NEAR(a[i], b[i], kSame) << what << " [" << i << "]";
}

// Everything that makes a rotor this rotor, compared field by field against a reference.
void expect_same_rotor(const mjModel* ref_m, const RotorRef& ref, const mjModel* m,
                       const RotorRef& r, const std::string& label) {
  const std::string tag = label + " rotor" + std::to_string(r.index);
  // Bodies: hub and both blades (masses, inertias, centres of mass, inertia frames).
  std::vector<std::pair<int, int>> bodies{{ref.hub_body, r.hub_body}};
  for (int k = 0; k < 2; ++k) bodies.emplace_back(ref.blades[k].body, r.blades[k].body);
  for (const auto& [b0, b1] : bodies) {
    const std::string what = tag + " body " + name_of(m, mjOBJ_BODY, b1);
    EXPECT_NEAR(m->body_mass[b1], ref_m->body_mass[b0], kSame) << what;
    expect_same_array(m->body_inertia + 3 * b1, ref_m->body_inertia + 3 * b0, 3, what + " inertia");
    expect_same_array(m->body_ipos + 3 * b1, ref_m->body_ipos + 3 * b0, 3, what + " ipos");
    expect_same_array(m->body_iquat + 4 * b1, ref_m->body_iquat + 4 * b0, 4, what + " iquat");
    ASSERT_EQ(m->body_geomnum[b1], ref_m->body_geomnum[b0]) << what;
    for (int g = 0; g < m->body_geomnum[b1]; ++g) {
      const int g0 = ref_m->body_geomadr[b0] + g, g1 = m->body_geomadr[b1] + g;
      EXPECT_EQ(m->geom_type[g1], ref_m->geom_type[g0]) << what;
      expect_same_array(m->geom_size + 3 * g1, ref_m->geom_size + 3 * g0, 3, what + " geom size");
      expect_same_array(m->geom_pos + 3 * g1, ref_m->geom_pos + 3 * g0, 3, what + " geom pos");
    }
  }
  // Blade placement on the hub: hinge offset and the 180 deg turn of blade 2.
  EXPECT_NEAR(r.hinge_offset_m, ref.hinge_offset_m, kSame) << tag;
  for (int k = 0; k < 2; ++k) {
    const int b0 = ref.blades[k].body, b1 = r.blades[k].body;
    expect_same_array(m->body_pos + 3 * b1, ref_m->body_pos + 3 * b0, 3, tag + " blade pos");
    expect_same_array(m->body_quat + 4 * b1, ref_m->body_quat + 4 * b0, 4, tag + " blade quat");
  }
  // Joints: the spin hinge and both blade hinges, with every property that shapes the
  // lead-lag dynamics and the stops.
  auto joint_of_dof = [](const mjModel* mm, int dof) { return mm->dof_jntid[dof]; };
  std::vector<std::pair<int, int>> dofs{{ref.spin_dof, r.spin_dof}};
  for (int k = 0; k < 2; ++k) dofs.emplace_back(ref.blades[k].hinge_dof, r.blades[k].hinge_dof);
  for (const auto& [d0, d1] : dofs) {
    const int j0 = joint_of_dof(ref_m, d0), j1 = joint_of_dof(m, d1);
    const std::string what = tag + " joint " + name_of(m, mjOBJ_JOINT, j1);
    EXPECT_EQ(m->jnt_type[j1], ref_m->jnt_type[j0]) << what;
    EXPECT_EQ(m->jnt_limited[j1], ref_m->jnt_limited[j0]) << what;
    expect_same_array(m->jnt_range + 2 * j1, ref_m->jnt_range + 2 * j0, 2, what + " range");
    expect_same_array(m->jnt_pos + 3 * j1, ref_m->jnt_pos + 3 * j0, 3, what + " pos");
    expect_same_array(m->jnt_solref + mjNREF * j1, ref_m->jnt_solref + mjNREF * j0, mjNREF,
                      what + " solreflimit");
    expect_same_array(m->jnt_solimp + mjNIMP * j1, ref_m->jnt_solimp + mjNIMP * j0, mjNIMP,
                      what + " solimplimit");
    EXPECT_EQ(m->dof_damping[d1], ref_m->dof_damping[d0]) << what;
    EXPECT_EQ(m->dof_frictionloss[d1], ref_m->dof_frictionloss[d0]) << what;
    EXPECT_EQ(m->dof_armature[d1], ref_m->dof_armature[d0]) << what;
    expect_same_array(m->dof_solref + mjNREF * d1, ref_m->dof_solref + mjNREF * d0, mjNREF,
                      what + " solreffriction");
  }
  // Blade hinge axes in the blade frame: identical in every rotor (the mirror of rotor 2 is
  // in its spin axis only, see hong_he.xml).
  for (int k = 0; k < 2; ++k) {
    const int j0 = joint_of_dof(ref_m, ref.blades[k].hinge_dof), j1 = joint_of_dof(m, r.blades[k].hinge_dof);
    expect_same_array(m->jnt_axis + 3 * j1, ref_m->jnt_axis + 3 * j0, 3, tag + " hinge axis");
  }
  // Spin axis: hub z with the rotor's sign.
  const int spin = joint_of_dof(m, r.spin_dof);
  EXPECT_EQ(m->jnt_axis[3 * spin + 0], 0.0) << tag;
  EXPECT_EQ(m->jnt_axis[3 * spin + 1], 0.0) << tag;
  EXPECT_EQ(m->jnt_axis[3 * spin + 2], r.spin_sign) << tag;
  // Motor actuator: a direct torque on the spin joint.
  EXPECT_EQ(m->actuator_trnid[2 * r.motor_actuator], spin) << tag;
  EXPECT_EQ(m->actuator_gear[6 * r.motor_actuator], 1.0) << tag;
  EXPECT_EQ(m->actuator_gear[6 * ref.motor_actuator], ref_m->actuator_gear[6 * ref.motor_actuator]);
}

TEST(Model, BothModelsLoadAndBuildASimulation) {
  for (auto& lm : both_models()) {
    ASSERT_TRUE(lm.model) << lm.label;
    EXPECT_EQ(lm.model->opt.timestep, 1e-4) << lm.label;  // the dt the convergence study picked
    EXPECT_EQ(lm.model->opt.integrator, mjINT_EULER) << lm.label;
    EXPECT_EQ(lm.model->opt.density, 0.0) << lm.label;  // MuJoCo's fluid model off
    Simulation sim(std::move(lm.model), lm.label);
    EXPECT_EQ(sim.n_rotors(), lm.label == "hong_he" ? 2 : 1);
    EXPECT_EQ(sim.n_elevons(), lm.label == "hong_he" ? 2 : 0);
  }
}

TEST(Model, EveryRotorInBothModelsIsTheSameUnit) {
  ModelPtr stand = load_model(bundled_model("test_stand.xml"));
  ModelPtr hong_he = load_model(bundled_model("hong_he.xml"));
  const auto stand_rotors = find_rotors(stand.get());
  const auto aircraft_rotors = find_rotors(hong_he.get());
  ASSERT_EQ(stand_rotors.size(), 1u);
  ASSERT_EQ(aircraft_rotors.size(), 2u);
  const RotorRef& ref = stand_rotors[0];
  for (const RotorRef& r : aircraft_rotors) expect_same_rotor(stand.get(), ref, hong_he.get(), r, "hong_he");
  // Rotor 2 against rotor 1 inside the aircraft, too (a direct check of the write-out).
  expect_same_rotor(hong_he.get(), aircraft_rotors[0], hong_he.get(), aircraft_rotors[1], "hong_he vs rotor1");
}

TEST(Model, RotorGeometryIsTheDocumentedOne) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  const RotorRef r = find_rotors(m.get()).at(0);
  // Hinge offset 18 mm (DESIGN 4.2: 15-20 mm).
  EXPECT_NEAR(r.hinge_offset_m, 0.018, 1e-12);
  // Compiled hinge axes in the blade frame: 45 deg skew, mirrored (rotor.xml).
  const double h = std::sqrt(0.5);
  const double* a1 = m->jnt_axis + 3 * m->dof_jntid[r.blades[0].hinge_dof];
  const double* a2 = m->jnt_axis + 3 * m->dof_jntid[r.blades[1].hinge_dof];
  EXPECT_NEAR(a1[0], h, 1e-7); EXPECT_NEAR(a1[1], 0, 1e-12); EXPECT_NEAR(a1[2], -h, 1e-7);
  EXPECT_NEAR(a2[0], h, 1e-7); EXPECT_NEAR(a2[1], 0, 1e-12); EXPECT_NEAR(a2[2], h, 1e-7);
  // Stops at +-20 deg, compiled to radians.
  for (int k = 0; k < 2; ++k) {
    const int j = m->dof_jntid[r.blades[k].hinge_dof];
    EXPECT_EQ(m->jnt_limited[j], 1);
    EXPECT_NEAR(m->jnt_range[2 * j], -20 * kDeg, 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], 20 * kDeg, 1e-12);
    EXPECT_GT(m->dof_frictionloss[r.blades[k].hinge_dof], 0.0);
    EXPECT_GT(m->dof_damping[r.blades[k].hinge_dof], 0.0);
  }
  // Blade 2 is blade 1 turned 180 deg about the shaft: same distance, opposite side.
  EXPECT_NEAR(m->body_pos[3 * r.blades[0].body], 0.018, 1e-12);
  EXPECT_NEAR(m->body_pos[3 * r.blades[1].body], -0.018, 1e-12);
  // Blade mass 9-13 g plus the 6 g grip (rotor.xml), motor bell as armature.
  EXPECT_NEAR(m->body_mass[r.blades[0].body], 0.017, 1e-12);
  EXPECT_NEAR(m->dof_armature[r.spin_dof], 3.7e-5, 1e-15);
}

TEST(Model, HongHeWeighsTheAircraftsMass) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  // Paper Table I: 2.25 kg with battery. Every body below the world is part of the aircraft.
  const int airframe = require_id(m.get(), mjOBJ_BODY, "airframe");
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) {
    EXPECT_EQ(m->body_rootid[b], airframe) << name_of(m.get(), mjOBJ_BODY, b);
    total += m->body_mass[b];
  }
  EXPECT_NEAR(total, 2.250, 0.001);
  EXPECT_NEAR(mj_getTotalmass(m.get()), total, 1e-12);
}

TEST(Model, OnlyTheLandingGearTouchesTheWorld) {
  const std::set<std::string> allowed{"gear1", "gear2", "gear3", "gear4", "floor", "pedestal", "pedestal_2"};
  for (auto& lm : both_models()) {
    const mjModel* m = lm.model.get();
    std::set<std::string> colliding;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_contype[g] != 0 || m->geom_conaffinity[g] != 0)
        colliding.insert(name_of(m, mjOBJ_GEOM, g));
    for (const auto& name : colliding) EXPECT_TRUE(allowed.count(name)) << lm.label << ": geom '" << name << "' collides";
    if (lm.label == "hong_he") {
      EXPECT_EQ(colliding, allowed);  // and all of them do
    } else {
      EXPECT_TRUE(colliding.empty());  // the stand has no contacts at all
    }
  }
}

TEST(Model, RotorsCounterRotate) {
  ModelPtr stand = load_model(bundled_model("test_stand.xml"));
  ModelPtr hong_he = load_model(bundled_model("hong_he.xml"));
  EXPECT_EQ(find_rotors(stand.get()).at(0).spin_sign, 1.0);
  const auto r = find_rotors(hong_he.get());
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].spin_sign, 1.0);
  EXPECT_EQ(r[1].spin_sign, -1.0);
  // Both thrust axes point the same way (hub z = body -z), rotors mirrored about the body
  // x-z plane at y = +-L.
  for (int i = 0; i < 9; ++i) EXPECT_EQ(r[0].R_PR[i], r[1].R_PR[i]);
  EXPECT_EQ(r[0].R_PR[8], -1.0);  // hub z = body -z: thrust along body -z (DESIGN 4.1)
  EXPECT_GT(r[0].p_PR[1], 0.0);
  EXPECT_EQ(r[0].p_PR[1], -r[1].p_PR[1]);
  EXPECT_EQ(r[0].p_PR[0], r[1].p_PR[0]);
  EXPECT_EQ(r[0].p_PR[2], r[1].p_PR[2]);
}

}  // namespace
}  // namespace hongsim
