// Determinism (DESIGN 3): same inputs => bit-identical state. Two simulations of one model
// with one input schedule, a reset simulation against a fresh one, a copied mjData against
// its original, the stand measuring one point twice (and after other points), and the stand
// sweep on one thread against two.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "physics/blade_element_rotor.h"
#include "sim/model.h"
#include "sim/simulation.h"
#include "stand/stand_rig.h"
#include "stand/stand_sweep.h"
#include "experiments/paper_suite.h"
#include "gap/metrics_gap.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

bool same_bits(const double* a, const double* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(double) * static_cast<std::size_t>(n)) == 0;
}

// Compares the whole dynamic state hongsim relies on, bit for bit.
void expect_same_state(const mjModel* m, const mjData* a, const mjData* b, const std::string& what) {
  EXPECT_TRUE(same_bits(&a->time, &b->time, 1)) << what << ": time";
  EXPECT_TRUE(same_bits(a->qpos, b->qpos, m->nq)) << what << ": qpos";
  EXPECT_TRUE(same_bits(a->qvel, b->qvel, m->nv)) << what << ": qvel";
  EXPECT_TRUE(same_bits(a->act, b->act, m->na)) << what << ": act";
  EXPECT_TRUE(same_bits(a->userdata, b->userdata, m->nuserdata)) << what << ": userdata";
  EXPECT_TRUE(same_bits(a->ctrl, b->ctrl, m->nu)) << what << ": ctrl";
  EXPECT_TRUE(same_bits(a->qacc_warmstart, b->qacc_warmstart, m->nv)) << what << ": qacc_warmstart";
  EXPECT_TRUE(same_bits(a->sensordata, b->sensordata, m->nsensordata)) << what << ": sensordata";
}

// A throttle and servo schedule with ramps, a once-per-revolution-like modulation and
// different commands per rotor, so every effect's state is exercised.
void apply_inputs(Simulation& sim, int k) {
  const double t = k * sim.model()->opt.timestep;
  const double base = std::min(0.62, 2.0 * t);
  for (int i = 0; i < sim.n_rotors(); ++i)
    sim.set_throttle(i, base + 0.05 * std::sin(2 * M_PI * 80 * t + i));
  for (int j = 0; j < sim.n_elevons(); ++j) sim.set_servo(j, 0.2 * std::sin(2 * M_PI * 3 * t + j));
}

void run(Simulation& sim, int from, int to) {
  for (int k = from; k < to; ++k) {
    apply_inputs(sim, k);
    sim.step();
  }
}

constexpr int kSteps = 4000;  // 0.4 s: spin-up, lift-off from the gear, servo moves

TEST(Determinism, TwoSimulationsWithTheSameInputsAreBitIdentical) {
  // Hong He on its landing gear (contacts, the free joint, both rotors, the servos).
  Simulation a(load_model(bundled_model("hong_he.xml")), "a");
  Simulation b(load_model(bundled_model("hong_he.xml")), "b");
  run(a, 0, kSteps);
  run(b, 0, kSteps);
  expect_same_state(a.model(), a.data(), b.data(), "two instances");
  // The run did something: the rotors spin and the aircraft moved.
  EXPECT_GT(std::fabs(a.data()->qvel[a.rotor_aero().rotors()[0].spin_dof]), 100.0);
}

TEST(Determinism, ResetRestoresEveryPieceOfState) {
  Simulation a(load_model(bundled_model("hong_he.xml")), "a");
  Simulation fresh(load_model(bundled_model("hong_he.xml")), "fresh");
  run(a, 0, kSteps / 2);
  a.reset();
  run(a, 0, kSteps / 2);
  run(fresh, 0, kSteps / 2);
  expect_same_state(a.model(), a.data(), fresh.data(), "reset vs fresh");
}

TEST(Determinism, CopiedDataContinuesIdentically) {
  // All persistent effect state is in mjData (userdata): a copy continues like the original.
  Simulation a(load_model(bundled_model("hong_he.xml")), "a");
  Simulation b(load_model(bundled_model("hong_he.xml")), "b");
  run(a, 0, kSteps / 2);
  mj_copyData(b.data(), b.model(), a.data());
  run(a, kSteps / 2, kSteps);
  run(b, kSteps / 2, kSteps);
  expect_same_state(a.model(), a.data(), b.data(), "copy");
}

void expect_same_measurement(const StandMeasurement& a, const StandMeasurement& b, const std::string& what) {
  const double fa[] = {a.thrust_n, a.moment_R_n_m[0], a.moment_R_n_m[1], a.moment_n_m,
                       a.thrust_azimuth_deg, a.shaft_torque_n_m, a.speed_rad_s, a.motor_current_a,
                       a.battery_current_a, a.hinge_peak_deg, a.hinge_swing_deg};
  const double fb[] = {b.thrust_n, b.moment_R_n_m[0], b.moment_R_n_m[1], b.moment_n_m,
                       b.thrust_azimuth_deg, b.shaft_torque_n_m, b.speed_rad_s, b.motor_current_a,
                       b.battery_current_a, b.hinge_peak_deg, b.hinge_swing_deg};
  for (std::size_t i = 0; i < sizeof fa / sizeof fa[0]; ++i)
    EXPECT_TRUE(same_bits(&fa[i], &fb[i], 1)) << what << ": field " << i << ": " << fa[i] << " vs " << fb[i];
}

TEST(Determinism, StandMeasuresThePointTheSameWayEveryTime) {
  StandOptions fast;
  fast.spin_up_s = 0.4;
  fast.settle_s = 0.15;
  fast.revolutions = 10;
  const StandPoint p{0.56, 0.08, 30.0, 0.0, 0.0};
  StandRig rig(load_model(bundled_model("test_stand.xml")), fast);
  const StandMeasurement first = rig.measure(p);
  const StandMeasurement again = rig.measure(p);  // from the same warm state
  expect_same_measurement(first, again, "same rig, twice");
  EXPECT_GT(first.moment_n_m, 0.1);  // a real cyclic point

  // Another rig that measured other points (another throttle, another inflow) first: the
  // warm-up from reset makes the point independent of the rig's history.
  StandRig other(load_model(bundled_model("test_stand.xml")), fast);
  other.measure({0.7, 0.05, 90.0, 0.0, 0.0});
  other.measure({0.56, 0.0, 0.0, 0.0, 3.0});
  expect_same_measurement(first, other.measure(p), "after other points");
}

TEST(Determinism, StandSweepDoesNotDependOnTheThreadCount) {
  StandSweepOptions o;
  o.thrust_fractions = {0.7, 1.0};
  o.amplitudes = {0, 0.1, 0.2};  // stand_json summarises A = 0, 0.1 and 0.2
  o.n_phases = 2;
  o.inflows_m_s = {0, 3};
  o.inflow_amplitudes = {0.05};
  o.inflow_phases = 2;
  o.convergence_dts = {2e-4, 1e-4};
  o.rig.spin_up_s = 0.3;
  o.rig.settle_s = 0.1;
  o.rig.revolutions = 5;
  o.quiet = true;
  o.threads = 1;
  const StandSweepResult one = run_stand_sweep(o);
  o.threads = 2;
  const StandSweepResult two = run_stand_sweep(o);
  // The JSON document holds every number the sweep reports; nlohmann::json prints doubles
  // in their shortest round-trip form, so equal text means equal bits.
  EXPECT_EQ(stand_json(one).dump(), stand_json(two).dump());
  expect_same_measurement(one.hover, two.hover, "hover");
  EXPECT_TRUE(same_bits(&one.hover_throttle, &two.hover_throttle, 1));
  ASSERT_EQ(one.modes.size(), two.modes.size());
  for (std::size_t i = 0; i < one.modes.size(); ++i)
    for (std::size_t k = 0; k < one.modes[i].modes.size(); ++k)
      EXPECT_TRUE(same_bits(&one.modes[i].modes[k].lambda_im, &two.modes[i].modes[k].lambda_im, 1));
}

// The paper suite's runs on one thread against two: every log bit for bit.
TEST(Determinism, PaperSuiteDoesNotDependOnTheThreadCount) {
  testing_support::ScratchDir dir("paper_threads");
  const std::string scenarios = (std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios").string();
  const auto index = dir.path / "paper.yaml";
  std::ofstream(index) << "comparisons:\n  - {id: hover.pos_err_max_m, metric: pos_err_max_m, sea: " << scenarios
                       << "/hover_sea.yaml, cea: " << scenarios << "/hover_cea.yaml, paper_sea: 0.02, paper_cea: 0.03, better: sea_lower}\n"
                       << "  - {id: wind.x_err_max_cm, metric: x_err_max_cm, sea: " << scenarios << "/wind_hover_sea.yaml, cea: "
                       << scenarios << "/wind_hover_cea.yaml, paper_sea: 6.6, paper_cea: 7.92, better: sea_lower}\n";
  PaperOptions o;
  o.index = index;
  o.overrides = {"duration=5"};
  o.quiet = true;
  std::vector<std::string> logs[2];
  for (int threads : {1, 2}) {
    o.threads = threads;
    o.out_dir = dir.path / ("t" + std::to_string(threads));
    for (const RunResult& r : run_paper_suite(o).runs) logs[threads - 1].push_back(testing_support::slurp(r.log_csv));
  }
  ASSERT_EQ(logs[0].size(), 4u);
  for (std::size_t i = 0; i < logs[0].size(); ++i) EXPECT_TRUE(logs[0][i] == logs[1][i]) << "run " << i;
}

// `gap --metrics` with one replay thread against two: the same verdict, values and report.
TEST(Determinism, MetricsGapDoesNotDependOnTheThreadCount) {
  testing_support::ScratchDir dir("metrics_gap_threads");
  const auto metrics = dir.path / "m.yaml";
  std::ofstream(metrics) << "stand: {revolutions: 6}\nmetrics:\n"
                            "  - {id: g, value: 70, sigma: 2, source: test, stand: gamma0_deg, at: {thrust_n: 9}}\n"
                            "  - {id: k, value: 4, sigma: 0.2, source: test, stand: k_a_n_m, at: {thrust_n: 9}}\n";
  gap::GapOptions o;
  o.metrics = metrics;
  o.entries = {"hinge_friction", "encoder_offset"};
  o.max_iterations = 3;
  o.quiet = true;
  o.plots = false;
  nlohmann::json out[2];
  for (int threads : {1, 2}) {
    o.threads = threads;
    o.out_dir = dir.path / ("t" + std::to_string(threads));
    out[threads - 1] = gap::run_metrics_gap(o).json;
    out[threads - 1].erase("wall_s");
    out[threads - 1].erase("metrics_file");
  }
  EXPECT_EQ(out[0].dump(), out[1].dump());
}

}  // namespace
}  // namespace hongsim
