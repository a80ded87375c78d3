// Contact gating (sim/contact_gate.h) must not change a single bit of the simulation:
// a tilted drop of Hong He onto the lab floor (touch-down on one foot after the other,
// bounce, settling) followed by a full-throttle take-off runs twice, with and without the
// gate, and the complete state is compared bit for bit after every step. The run must
// exercise both branches (collision skipped in the air, run on the ground).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "physics/rotor_geometry.h"
#include "sim/contact_gate.h"
#include "sim/model.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

bool same_bits(const double* a, const double* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(double) * n) == 0;
}

// Starts the airframe above the floor, tilted and moving, rotors idling.
void start_drop(Simulation& sim) {
  sim.reset();
  mjData* d = sim.data();
  const mjModel* m = sim.model();
  const int free = m->body_jntadr[require_id(m, mjOBJ_BODY, "airframe")];
  double* q = d->qpos + m->jnt_qposadr[free];
  double* v = d->qvel + m->jnt_dofadr[free];
  // Standing quat (0 1 0 0) tilted by ~6 deg about world x and ~3 deg about world y.
  const double q_stand[4] = {0, 1, 0, 0};
  double q_tilt[4], axis[3] = {1, 0.5, 0};
  mju_normalize3(axis);
  mju_axisAngle2Quat(q_tilt, axis, 0.11);
  mju_mulQuat(q + 3, q_tilt, q_stand);
  q[0] = 0.05;
  q[1] = -0.02;
  q[2] = 0.42;  // lowest foot ~6 cm above the floor
  v[0] = 0.3;   // sliding along x at touch-down
  v[1] = -0.1;
  v[2] = -0.5;
  v[3] = 0.4;   // and turning
  for (const RotorRef& r : find_rotors(m)) d->qvel[r.spin_dof] = 200.0;
  for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, 0.05);
  for (int j = 0; j < sim.n_elevons(); ++j) sim.set_servo(j, 0.0);
}

TEST(ContactGating, DropLandingAndTakeoffAreBitIdentical) {
  Simulation gated(load_model(bundled_model("hong_he.xml")), "gated");
  Simulation plain(load_model(bundled_model("hong_he.xml")), "plain");
  plain.set_contact_gating(false);
  start_drop(gated);
  start_drop(plain);
  const mjModel* m = gated.model();
  const int steps_drop = static_cast<int>(std::lround(0.5 / m->opt.timestep));
  const int steps_total = static_cast<int>(std::lround(1.0 / m->opt.timestep));

  int skipped = 0, touching = 0, airborne_after_touch = 0, max_ncon = 0;
  bool touched = false;
  for (int k = 0; k < steps_total; ++k) {
    if (k == steps_drop)
      for (int i = 0; i < gated.n_rotors(); ++i) { gated.set_throttle(i, 1.0); plain.set_throttle(i, 1.0); }
    gated.step();
    plain.step();
    ASSERT_FALSE(plain.collision_skipped());
    skipped += gated.collision_skipped();
    const mjData* a = gated.data();
    const mjData* b = plain.data();
    if (gated.collision_skipped()) {
      ASSERT_EQ(b->ncon, 0) << "gate skipped a step with contacts, step " << k;
    }
    max_ncon = std::max(max_ncon, b->ncon);
    touched = touched || b->ncon > 0;
    touching += b->ncon > 0;
    if (touched && gated.collision_skipped()) ++airborne_after_touch;
    ASSERT_EQ(a->ncon, b->ncon) << "step " << k;
    ASSERT_EQ(a->nefc, b->nefc) << "step " << k;
    ASSERT_EQ(a->time, b->time);
    ASSERT_TRUE(same_bits(a->qpos, b->qpos, m->nq)) << "qpos differs at step " << k;
    ASSERT_TRUE(same_bits(a->qvel, b->qvel, m->nv)) << "qvel differs at step " << k;
    ASSERT_TRUE(same_bits(a->qacc, b->qacc, m->nv)) << "qacc differs at step " << k;
    ASSERT_TRUE(same_bits(a->act, b->act, m->na)) << "act differs at step " << k;
    ASSERT_TRUE(same_bits(a->ctrl, b->ctrl, m->nu)) << "ctrl differs at step " << k;
    ASSERT_TRUE(same_bits(a->qfrc_constraint, b->qfrc_constraint, m->nv)) << "step " << k;
    ASSERT_TRUE(same_bits(a->sensordata, b->sensordata, m->nsensordata)) << "step " << k;
    ASSERT_TRUE(same_bits(a->userdata, b->userdata, m->nuserdata)) << "step " << k;
  }
  // Both branches were taken: in the air before touch-down, on the ground, and in the air
  // again after the take-off.
  EXPECT_GT(skipped, 100);
  EXPECT_GT(touching, 100);
  EXPECT_GT(max_ncon, 1);  // more than one foot down
  EXPECT_GT(airborne_after_touch, 100) << "the take-off never left the ground";
}

TEST(ContactGating, AnswersForTheBundledPoses) {
  ModelPtr model = load_model(bundled_model("hong_he.xml"));
  const mjModel* m = model.get();
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  ContactGate gate(m);
  EXPECT_TRUE(gate.supported());
  EXPECT_EQ(gate.n_pairs(), 12);  // 4 feet x (floor, 2 pedestal rails)
  // Standing on the floor and on the pedestal, sunk 0.1 mm: contact possible (and MuJoCo
  // finds it).
  const int qz = m->jnt_qposadr[m->body_jntadr[require_id(m, mjOBJ_BODY, "airframe")]] + 2;
  for (const char* key : {"ground", "pedestal"}) {
    mj_resetDataKeyframe(m, d, require_id(m, mjOBJ_KEY, key));
    d->qpos[qz] -= 1e-4;
    EXPECT_FALSE(gate.contacts_impossible(m, d)) << key;
    mj_forward(m, d);
    EXPECT_EQ(d->ncon, 4) << key;
  }
  // 0.5 mm above the floor: still "possible" (1 mm of safety, margin 0); 1 m up: not.
  mj_resetDataKeyframe(m, d, require_id(m, mjOBJ_KEY, "ground"));
  d->qpos[qz] += 0.0005;
  EXPECT_FALSE(gate.contacts_impossible(m, d));
  d->qpos[qz] += 1.0;
  EXPECT_TRUE(gate.contacts_impossible(m, d));
  // Non-finite state: never gated (mj_step1 would reset it to the standing pose).
  d->qvel[0] = NAN;
  EXPECT_FALSE(gate.contacts_impossible(m, d));
  d->qvel[0] = 0;
  // A geom made collidable at run time is picked up: a rotor blade (behind hinges) is not
  // supported, so the gate then always answers "possible".
  const int blade_geom = m->body_geomadr[require_id(m, mjOBJ_BODY, "rotor1_blade1")];
  model->geom_contype[blade_geom] = 1;
  model->geom_conaffinity[blade_geom] = 1;
  EXPECT_FALSE(gate.contacts_impossible(m, d));
  EXPECT_FALSE(gate.supported());
}

TEST(ContactGating, StandHasNothingToCollide) {
  Simulation gated(load_model(bundled_model("test_stand.xml")), "gated");
  Simulation plain(load_model(bundled_model("test_stand.xml")), "plain");
  plain.set_contact_gating(false);
  for (Simulation* s : {&gated, &plain}) s->set_throttle(0, 0.5);
  for (int k = 0; k < 2000; ++k) {
    gated.step();
    plain.step();
    ASSERT_TRUE(gated.collision_skipped());
    ASSERT_TRUE(same_bits(gated.data()->qpos, plain.data()->qpos, gated.model()->nq)) << "step " << k;
    ASSERT_TRUE(same_bits(gated.data()->sensordata, plain.data()->sensordata, gated.model()->nsensordata));
  }
}

}  // namespace
}  // namespace hongsim
