// A main wing of another chord (sim/wing_chord_model.h, library entry wing_chord): the variant
// keeps the aircraft's mass, balance and leading edge, hangs the elevons on the new trailing
// edge, scales the aspect ratios, and is what a scenario overlay of the chord flies, at both
// rotor fidelities; the flap variant composes with it. Elevons of another chord (gap-eval's
// out-of-library case) keep their hinge line and the balance, and lose mass with area.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "physics/blade_flap.h"
#include "sim/flight_rig.h"
#include "sim/model_variant.h"
#include "sim/params.h"
#include "sim/scenario.h"
#include "sim/simulation.h"
#include "sim/wing_chord_model.h"

namespace hongsim {
namespace {

struct Pose {
  double mass, com_z, le_z, elevon_z, servo_z;
};

Pose pose(const mjModel* m) {
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());
  const int body = mj_name2id(m, mjOBJ_BODY, "airframe"), wing = mj_name2id(m, mjOBJ_GEOM, "main_wing");
  return {m->body_subtreemass[body], d->subtree_com[3 * body + 2] - d->xpos[3 * body + 2],
          m->geom_pos[3 * wing + 2] - m->geom_size[3 * wing + 2],
          m->body_pos[3 * mj_name2id(m, mjOBJ_BODY, "elevon1") + 2],
          m->geom_pos[3 * mj_name2id(m, mjOBJ_GEOM, "servo1") + 2]};
}

// The hover scenario's model with `sets` (scenario keys) applied.
ModelPtr hover_model(const std::vector<std::string>& sets) {
  return scenario_model(load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml", sets));
}

ModelPtr with_chord(double chord) {
  return load_model_with_overlays(bundled_model("hong_he.xml"),
                                  [chord](mjModel* m) { set_param(m, "wing_aero.wing.chord", {chord}); });
}

TEST(WingChordModel, KeepsMassBalanceAndLeadingEdgeAndMovesTheTrailingEdge) {
  ModelPtr nominal = load_model(bundled_model("hong_he.xml"));
  EXPECT_FALSE(wants_wing_chord_variant(nominal.get()));
  const double c0 = geometric_wing_chord(nominal.get());
  EXPECT_NEAR(c0, 0.22, 1e-12);
  const Pose p0 = pose(nominal.get());
  for (double chord : {0.18, 0.26}) {
    ModelPtr m = with_chord(chord);
    EXPECT_NEAR(geometric_wing_chord(m.get()), chord, 1e-12);
    const Pose p = pose(m.get());
    EXPECT_NEAR(p.mass, p0.mass, 1e-12);
    EXPECT_NEAR(p.com_z, p0.com_z, 1e-9) << "the battery trims the balance";
    EXPECT_NEAR(p.le_z, p0.le_z, 1e-12);
    EXPECT_NEAR(p.elevon_z - p0.elevon_z, chord - c0, 1e-12);
    EXPECT_NEAR(p.servo_z - p0.servo_z, chord - c0, 1e-12);
    EXPECT_NEAR(param(m.get(), "wing_aero.wing.aspect_ratio"), 4.86 * c0 / chord, 1e-9);
    EXPECT_NEAR(param(m.get(), "wing_aero.elevon.aspect_ratio"), 4.86 * c0 / chord, 1e-9);
    EXPECT_NO_THROW(Simulation sim(std::move(m)));  // wing_aero's geometry check passes
  }
}

TEST(WingChordModel, AScenarioOverlayFliesTheVariantAtBothFidelitiesAndWithFlap) {
  for (const char* rotor : {"blade_resolved", "quasi_steady"}) {
    ModelPtr m = hover_model({"effects.wing_aero.wing.chord=0.25", std::string("rotor_model=") + rotor});
    EXPECT_NEAR(geometric_wing_chord(m.get()), 0.25, 1e-12) << rotor;
  }
  ModelPtr m = hover_model({"effects.wing_aero.wing.chord=0.2", "effects.blade_flap.enabled=1"});
  EXPECT_NEAR(geometric_wing_chord(m.get()), 0.2, 1e-12);
  EXPECT_GE(blade_flap_joint(m.get(), 1, 0), 0);
  EXPECT_NO_THROW(Simulation sim(std::move(m)));
}

TEST(WingChordModel, ElevonsOfAnotherChordKeepTheirHingeLineAndTheBalance) {
  ModelPtr nominal = load_model(bundled_model("hong_he.xml"));
  EXPECT_FALSE(wants_planform_variant(nominal.get()));
  const double c0 = geometric_elevon_chord(nominal.get());
  EXPECT_NEAR(c0, 0.06, 1e-12);
  const Pose p0 = pose(nominal.get());
  const double mass0 = nominal->body_mass[mj_name2id(nominal.get(), mjOBJ_BODY, "elevon2")];  // its geom's
  for (const char* rotor : {"blade_resolved", "quasi_steady"}) {
    ModelPtr m = hover_model({"effects.wing_aero.elevon.chord=0.036", std::string("rotor_model=") + rotor});
    EXPECT_NEAR(geometric_elevon_chord(m.get()), 0.036, 1e-12) << rotor;
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, "elevon2_geom");
    EXPECT_NEAR(m->geom_pos[3 * g + 2] - m->geom_size[3 * g + 2], 0.0, 1e-12) << "the hinge line stays";
    EXPECT_NEAR(m->body_mass[mj_name2id(m.get(), mjOBJ_BODY, "elevon2")], mass0 * 0.6, 1e-12);
    const Pose p = pose(m.get());
    EXPECT_NEAR(p.mass, p0.mass - 2 * 0.4 * mass0, 1e-9);
    // The battery keeps the first moment; the nominal 0.03 mm off the origin then moves by 0.5 %.
    EXPECT_NEAR(p.com_z, p0.com_z, 1e-6) << "the battery trims the balance";
    EXPECT_NEAR(p.elevon_z, p0.elevon_z, 1e-12);
    EXPECT_NEAR(param(m.get(), "wing_aero.elevon.aspect_ratio"), 4.86, 1e-9) << "the wing's";
    EXPECT_NO_THROW(Simulation sim(std::move(m)));  // wing_aero's geometry check passes
  }
}

}  // namespace
}  // namespace hongsim
