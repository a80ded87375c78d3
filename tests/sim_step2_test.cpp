// Simulation::step2 is MuJoCo's mj_step2 with the body wrenches folded into generalized
// forces by WrenchFold and the acceleration-stage sensors evaluated only when due. Checked
// here against MuJoCo itself: WrenchFold against mj_applyFT per body, a stepped trajectory
// against mj_step2, the load cell (which reads xfrc_applied through cfrc_ext) against the
// every-step value, and the IMU samples with the accelerometer at 1 kHz bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fsw/rate_timer.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/simulation.h"
#include "sim/wrench_fold.h"

namespace hongsim {
namespace {

// Hong He in the air, rotors at hover speed, hinges and elevons deflected and moving.
void set_general_state(Simulation& sim, unsigned seed) {
  mjData* d = sim.data();
  const mjModel* m = sim.model();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  d->qpos[2] = 1.0;
  const double q[4] = {0.1, 0.9, 0.2, -0.3};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (int i = 0; i < 4; ++i) d->qpos[3 + i] = q[i] / n;
  for (int i = 7; i < m->nq; ++i) d->qpos[i] = 0.2 * u(rng);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 2.0 * u(rng);
  for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, 0.56);
}

TEST(SimWrenchFold, EqualsMujocoApplyFtPerBody) {
  for (const char* file : {"hong_he.xml", "test_stand.xml"}) {
    Simulation sim(load_model(bundled_model(file)), file);
    const mjModel* m = sim.model();
    mjData* d = sim.data();
    set_general_state(sim, 7);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<double> xfrc(6 * m->nbody);
    for (double& x : xfrc) x = u(rng);
    std::vector<double> reference(m->nv, 0.0), folded(m->nv, 0.0);
    for (int b = 1; b < m->nbody; ++b)
      mj_applyFT(m, d, &xfrc[6 * b], &xfrc[6 * b + 3], d->xipos + 3 * b, b, reference.data());
    WrenchFold fold(m);
    fold.apply(m, d, xfrc.data(), folded.data());
    for (int i = 0; i < m->nv; ++i)
      EXPECT_NEAR(folded[i], reference[i], 1e-12 * (1.0 + std::fabs(reference[i]))) << file << " dof " << i;
  }
}

TEST(SimStep2, TrajectoryEqualsMujocoStep2) {
  Simulation a(load_model(bundled_model("hong_he.xml")), "fold");
  Simulation b(load_model(bundled_model("hong_he.xml")), "mujoco");
  a.set_explicit_damping(false);  // mj_step2 integrates the damping implicitly
  for (Simulation* s : {&a, &b}) set_general_state(*s, 11);
  const mjModel* m = a.model();
  double max_dq = 0.0;
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step1();
    b.apply_effects();
    mj_step2(b.model(), b.data());
    for (int i = 0; i < m->nq; ++i) max_dq = std::max(max_dq, std::fabs(a.data()->qpos[i] - b.data()->qpos[i]));
    for (int i = 0; i < m->nsensordata; ++i)
      ASSERT_NEAR(a.data()->sensordata[i], b.data()->sensordata[i], 1e-7 * (1 + std::fabs(b.data()->sensordata[i])))
          << "sensor value " << i << " step " << k;
  }
  // Rounding-level differences only (the blades spin 10 rad in 200 steps).
  EXPECT_LT(max_dq, 1e-9);
  // The hosts see xfrc_applied as the effects left it.
  for (int i = 0; i < 6 * m->nbody; ++i) EXPECT_NEAR(a.data()->xfrc_applied[i], b.data()->xfrc_applied[i], 1e-6);
}

TEST(SimStep2, LoadCellEqualsMujocoStep2) {
  Simulation a(load_model(bundled_model("test_stand.xml")), "fold");
  Simulation b(load_model(bundled_model("test_stand.xml")), "mujoco");
  a.set_explicit_damping(false);
  for (Simulation* s : {&a, &b}) set_general_state(*s, 5);
  for (int k = 0; k < 100; ++k) {
    a.step();
    b.step1();
    b.apply_effects();
    mj_step2(b.model(), b.data());
  }
  const mjModel* m = a.model();
  for (int i = 0; i < m->nsensordata; ++i)
    EXPECT_NEAR(a.data()->sensordata[i], b.data()->sensordata[i], 1e-8 * (1 + std::fabs(b.data()->sensordata[i])))
        << "sensor value " << i;
}

TEST(SimStep2, AccelerometerAtImuRateGivesTheImuTheSameSamples) {
  Simulation every(load_model(bundled_model("hong_he.xml")), "every step");
  Simulation rated(load_model(bundled_model("hong_he.xml")), "1 kHz");
  rated.set_acc_sensor_rate(1000.0);
  for (Simulation* s : {&every, &rated}) {
    const double p_W[3] = {0, 0, 1}, q_WB[4] = {0, 1, 0, 0};
    hold_airframe(s->mutable_model(), s->data(), p_W, q_WB);
    for (int i = 0; i < s->n_rotors(); ++i) s->set_throttle(i, 0.56);
  }
  const mjModel* m = every.model();
  const int acc = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "imu_accel")];
  RateTimer imu(1000.0);
  int samples = 0, stale = 0;
  for (int k = 0; k < 3000; ++k) {
    every.step1();
    rated.step1();
    if (imu.due(every.data()->time)) {  // what the IMU reads on its tick
      ++samples;
      for (int i = 0; i < 3; ++i)
        ASSERT_EQ(every.data()->sensordata[acc + i], rated.data()->sensordata[acc + i]) << "step " << k;
    } else if (every.data()->sensordata[acc] != rated.data()->sensordata[acc]) {
      ++stale;  // between ticks the rated one holds the last value
    }
    every.apply_effects();
    rated.apply_effects();
    every.step2();
    rated.step2();
  }
  EXPECT_EQ(samples, 300);
  EXPECT_GT(stale, 2000);  // it really skipped
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(every.data()->qpos[i], rated.data()->qpos[i]);
}

// Explicit damping (MuJoCo's eulerdamp off) against MuJoCo 2.2.2's implicit Euler: the
// stiffest damped dof is the elevon (h b / M = 0.11); a 10 deg servo step and the blades'
// lead-lag motion at hover come out the same to a small fraction of their amplitudes.
TEST(SimStep2, ExplicitDampingMatchesImplicitEuler) {
  Simulation exp_(load_model(bundled_model("hong_he.xml")), "explicit");
  Simulation imp(load_model(bundled_model("hong_he.xml")), "implicit");
  imp.set_explicit_damping(false);
  ASSERT_TRUE(exp_.explicit_damping());
  EXPECT_GT(exp_.damping_ratio(), 0.05);
  EXPECT_LE(exp_.damping_ratio(), Simulation::kExplicitDampingLimit);
  const mjModel* m = imp.model();
  const int elevon = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "elevon1_hinge")];
  const int hinge = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "rotor1_blade1_hinge")];
  for (Simulation* s : {&exp_, &imp}) {
    const double p_W[3] = {0, 0, 1}, q_WB[4] = {0, 1, 0, 0};
    hold_airframe(s->mutable_model(), s->data(), p_W, q_WB);
    for (int i = 0; i < s->n_rotors(); ++i) s->set_throttle(i, 0.56);
    s->set_servo(0, 10 * M_PI / 180);
  }
  double max_elevon = 0, max_hinge = 0, hinge_amplitude = 0;
  for (int k = 0; k < 3000; ++k) {
    exp_.step();
    imp.step();
    max_elevon = std::max(max_elevon, std::fabs(exp_.data()->qpos[elevon] - imp.data()->qpos[elevon]));
    max_hinge = std::max(max_hinge, std::fabs(exp_.data()->qpos[hinge] - imp.data()->qpos[hinge]));
    hinge_amplitude = std::max(hinge_amplitude, std::fabs(imp.data()->qpos[hinge]));
  }
  EXPECT_NEAR(imp.data()->qpos[elevon], 10 * M_PI / 180, 0.01);  // the servo did move
  EXPECT_LT(max_elevon, 0.02 * 10 * M_PI / 180);
  EXPECT_GT(hinge_amplitude, 1e-3);
  EXPECT_LT(max_hinge, 0.02 * hinge_amplitude);
}

TEST(SimStep2, RejectsNegativeAccSensorRate) {
  Simulation sim(load_model(bundled_model("test_stand.xml")), "stand");
  EXPECT_THROW(sim.set_acc_sensor_rate(-1.0), std::invalid_argument);
  EXPECT_THROW(sim.set_acc_sensor_rate(std::nan("")), std::invalid_argument);
}

TEST(FswRateTimer, StartsAtItsFirstCallWithoutCatchingUp) {
  RateTimer t(1000.0);
  int fired = 0;
  // First called at t = 1.00005 s, stepped at 10 kHz to 1.00995 s: the 9 ticks 1.001 ...
  // 1.009 s, not the 1009 since t = 0.
  for (int k = 0; k < 100; ++k) fired += t.due(1.00005 + k * 1e-4);
  EXPECT_EQ(fired, 9);
  t.reset();
  fired = 0;
  for (int k = 0; k < 100; ++k) fired += t.due(2.0 + k * 1e-4);  // on a tick: fires at once
  EXPECT_EQ(fired, 10);
  RateTimer e(910.0);
  fired = 0;
  for (int k = 0; k < 10000; ++k) fired += e.due(0.5 + k * 1e-4);
  EXPECT_EQ(fired, 910);
}

}  // namespace
}  // namespace hongsim
