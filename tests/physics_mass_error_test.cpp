// mass_error.delta_kg: a payload the model lacks, at the aircraft's centre of mass. The
// total mass grows by delta, the centre of mass stays (with and without com_offset), only
// the airframe body changes; the flight software keeps the nominal mass; and a held hover
// needs (m + delta)/m of the thrust.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "fsw/flight_software.h"
#include "physics/blade_element_rotor.h"
#include "sim/flight_rig.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

struct MassProps {
  double total, com_W[3];
};

MassProps mass_props(const Simulation& sim) {
  const mjModel* m = sim.model();
  DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  const int b = require_id(m, mjOBJ_BODY, "airframe");
  MassProps p{m->body_subtreemass[b], {0, 0, 0}};
  for (int i = 0; i < 3; ++i) p.com_W[i] = d->subtree_com[3 * b + i];
  return p;
}

Simulation make(double delta, bool com_offset) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  set_param(m.get(), "mass_error.delta_kg", {delta});
  set_param(m.get(), "com_offset.enabled", {com_offset ? 1.0 : 0.0});
  return Simulation(std::move(m), "mass_error");
}

TEST(PhysicsMassError, TotalMassGrowsByDeltaAndTheCentreOfMassStays) {
  const double delta = 0.4;
  for (bool com_offset : {true, false}) {
    Simulation ref = make(0.0, com_offset), heavy = make(delta, com_offset);
    const MassProps a = mass_props(ref), b = mass_props(heavy);
    EXPECT_NEAR(b.total, a.total + delta, 1e-12) << com_offset;
    EXPECT_NEAR(mj_getTotalmass(heavy.model()), mj_getTotalmass(ref.model()) + delta, 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.com_W[i], a.com_W[i], 1e-12) << com_offset << " axis " << i;
    const mjModel* m0 = ref.model();
    const mjModel* m1 = heavy.model();
    const int airframe = require_id(m1, mjOBJ_BODY, "airframe");
    for (int k = 0; k < m1->nbody; ++k) {
      EXPECT_EQ(m1->body_mass[k], m0->body_mass[k] + (k == airframe ? delta : 0.0)) << k;
      for (int i = 0; i < 3; ++i) EXPECT_EQ(m1->body_inertia[3 * k + i], m0->body_inertia[3 * k + i]) << k;
    }
  }
}

TEST(PhysicsMassError, ComOffsetStillMovesTheCentreOfMass) {
  // With the payload at the centre of mass, com_offset's shift of the aircraft's centre of
  // mass is the same as without it.
  const MassProps off = mass_props(make(0.4, false)), on = mass_props(make(0.4, true));
  const MassProps off0 = mass_props(make(0.0, false)), on0 = mass_props(make(0.0, true));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(on.com_W[i] - off.com_W[i], on0.com_W[i] - off0.com_W[i], 1e-12) << i;
  EXPECT_GT(std::fabs(on0.com_W[0] - off0.com_W[0]), 1e-3);  // the bundled offset is 2 mm along x
}

struct Hover {
  double thrust_n;     // both rotors, mean over flight time 0.5 .. 1.5 s
  double fsw_hover_n;  // what the flight software thinks hover needs
  double mass_kg;      // the simulated aircraft's
};

Hover hover(double delta) {
  test::TempMjcfDir dir("mass_error_" + std::to_string(delta));
  dir.replace("hong_he.xml", "<numeric name=\"mass_error.delta_kg\" data=\"0\"/>",
              "<numeric name=\"mass_error.delta_kg\" data=\"" + std::to_string(delta) + "\"/>");
  Scenario s = load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml");
  s.model = dir.path("hong_he.xml");
  FlightRig rig(s, 1);
  double sum = 0;
  int n = 0;
  while (rig.flight_time() < 1.5) {
    rig.step();
    if (rig.flight_time() >= 0.5) {
      for (int i = 0; i < 2; ++i)
        sum += rig.sim().rotor_aero().telemetry(rig.sim().data(), i)[RotorAeroTelemetry::kThrust];
      ++n;
    }
  }
  const int airframe = require_id(rig.sim().model(), mjOBJ_BODY, "airframe");
  return {sum / n, rig.fsw().hover_thrust_n(), rig.sim().model()->body_subtreemass[airframe]};
}

TEST(PhysicsMassError, AHeldHoverNeedsProportionallyMoreThrust) {
  const double delta = 0.3;
  const Hover nominal = hover(0.0), heavy = hover(delta);
  EXPECT_NEAR(heavy.mass_kg, nominal.mass_kg + delta, 1e-9);
  EXPECT_EQ(heavy.fsw_hover_n, nominal.fsw_hover_n);  // the flight software does not know
  const double expect = (nominal.mass_kg + delta) / nominal.mass_kg;  // 1.13
  std::printf("  mass error 0.3 kg: hover thrust %.3f -> %.3f N (ratio %.4f, (m+delta)/m %.4f)\n",
              nominal.thrust_n, heavy.thrust_n, heavy.thrust_n / nominal.thrust_n, expect);
  EXPECT_NEAR(heavy.thrust_n / nominal.thrust_n, expect, 0.02 * expect)
      << nominal.thrust_n << " N -> " << heavy.thrust_n << " N";
}

}  // namespace
}  // namespace hongsim
