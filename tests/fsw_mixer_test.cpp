// Mixer plugins (plugins/sea, plugins/cea) through the plugin ABI and loader
// (src/fsw/plugin_abi.h, src/fsw/plugin_loader.h): the inverse check against the paper's
// effectiveness, eqs. (1)-(2); the equal distribution of eq. (3); saturation priority and
// flags; the phase and lag-compensation signs derived from the MJCF geometry; amplitude
// headroom, deadzone and battery compensation; loading by name and its errors.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "../plugins/common/effectiveness.h"
#include "fsw/plugin_abi.h"
#include "fsw/plugin_loader.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "support/alloc_counter.h"
#include "support/error_of.h"

namespace hongsim {
namespace {

using hongsim::testing_support::error_of;

namespace fs = std::filesystem;

constexpr double kDeg = M_PI / 180.0;

// Hover-class values (not calibrated; the scenarios carry the calibrated ones): K_t is the
// slope of the thrust curve at hover (T ~ 29.7 N U^2 => dT/dU = 36 N at U = 0.61), C0 puts
// 11 N per rotor at U = 0.61; K_a from the PULSAR class (0.6 N m at A = 0.1); elevon
// effectiveness from a ~10 m/s slipstream over a 0.2 m x 0.06 m elevon (estimate).
constexpr double kKt = 36.0, kC0 = 0.3, kL = 0.26, kKa = 6.0, kKe = 0.5, kKep = 0.45;
constexpr double kGamma0Deg = 30.0, kAmax = 0.2, kElevonMaxDeg = 30.0, kVnom = 22.2;

PluginConfig sea_config() {
  return {{"K_t", kKt}, {"C0", kC0}, {"L", kL}, {"K_a", kKa}, {"gamma0_deg", kGamma0Deg},
          {"A_max", kAmax}, {"A_deadzone", 0.0}, {"K_e", kKe}, {"elevon_max_deg", kElevonMaxDeg},
          {"V_nominal", kVnom}, {"battery_comp_amplitude", 0}, {"battery_comp_nominal", 0},
          {"battery_comp_max", 1.3}};
}

PluginConfig cea_config() {
  return {{"K_t", kKt}, {"C0", kC0}, {"L", kL}, {"K_e", kKe}, {"K_e_pitch", kKep},
          {"elevon_max_deg", kElevonMaxDeg}, {"V_nominal", kVnom}, {"battery_comp_nominal", 0},
          {"battery_comp_max", 1.3}};
}

hsMixerInput input(double f, double tx, double ty, double tz, double v_bat = kVnom) {
  hsMixerInput in{};
  in.thrust = f;
  in.torque[0] = tx;
  in.torque[1] = ty;
  in.torque[2] = tz;
  in.battery_voltage = v_bat;
  return in;
}

hsMixerOutput run(MixerPlugin& p, const hsMixerInput& in) {
  hsMixerOutput out;
  p.step(in, out);
  return out;
}

// The paper's actuator-to-wrench map, eq. (1) x eq. (2), written out here independently of
// the plugins' effectiveness.h (plus the elevons' pitch for the CEA, DESIGN §5): thrust
// K_t (C_i - C0); tau_x = L (T_2 - T_1); tau_y = K_a (a_1 + a_2) with a_i = A_i cos phi_i,
// + the elevons' -K_ep h_j; tau_z = K_e (delta_1 + delta_2), h_1 = delta_1, h_2 = -delta_2.
struct Wrench4 { double f, tx, ty, tz; };
Wrench4 paper_wrench(const hsMixerOutput& o, double K_a, double K_ep) {
  const double T1 = kKt * (o.nominal[0] - kC0), T2 = kKt * (o.nominal[1] - kC0);
  const double a1 = o.amplitude[0] * std::cos(o.phase[0]), a2 = o.amplitude[1] * std::cos(o.phase[1]);
  return {T1 + T2, -kL * T1 + kL * T2,
          K_a * (a1 + a2) - K_ep * (o.servo[0] + o.servo[1]),
          kKe * (o.deflection[0] + o.deflection[1])};
}

int count_flags(const hsMixerOutput& o) {
  int n = o.thrust_saturated != 0;
  for (int k = 0; k < 3; ++k) n += o.torque_saturated_positive[k] + o.torque_saturated_negative[k];
  return n;
}

// Throttle of rotor i over one revolution at the given demand.
std::vector<double> revolution(MixerPlugin& p, hsMixerInput in, int rotor, int n) {
  std::vector<double> u(n);
  for (int k = 0; k < n; ++k) {
    in.rotor_angle[rotor] = 2 * M_PI * k / n;
    u[k] = run(p, in).throttle[rotor];
  }
  return u;
}

// Field by field (memcmp would also compare padding).
bool same(const hsMixerOutput& a, const hsMixerOutput& b) {
  bool eq = a.allocated_thrust == b.allocated_thrust && a.thrust_saturated == b.thrust_saturated;
  for (int i = 0; i < 2; ++i)
    eq = eq && a.throttle[i] == b.throttle[i] && a.servo[i] == b.servo[i] && a.nominal[i] == b.nominal[i] &&
         a.amplitude[i] == b.amplitude[i] && a.phase[i] == b.phase[i] && a.deflection[i] == b.deflection[i];
  for (int k = 0; k < 3; ++k)
    eq = eq && a.allocated_torque[k] == b.allocated_torque[k] &&
         a.torque_saturated_positive[k] == b.torque_saturated_positive[k] &&
         a.torque_saturated_negative[k] == b.torque_saturated_negative[k];
  return eq;
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

fs::path fixture_dir() { return default_plugin_dir() / "testing"; }

// ---- effectiveness and allocation -----------------------------------------------------------

TEST(FswMixerEffectiveness, SeaAllocationIsEquation3) {
  mixer::EffectivenessParams p{kKt, kL, kKa, kKe, 0.0};
  mixer::Allocation M;
  ASSERT_TRUE(mixer::allocation_matrix(mixer::effectiveness_matrix(p), M));
  // eq. (3), rows C1, C2, A1, A2, delta1, delta2; columns f, tau_x, tau_y, tau_z.
  const double eq3[6][4] = {{1 / (2 * kKt), -1 / (2 * kL * kKt), 0, 0},
                            {1 / (2 * kKt), 1 / (2 * kL * kKt), 0, 0},
                            {0, 0, 1 / (2 * kKa), 0},
                            {0, 0, 1 / (2 * kKa), 0},
                            {0, 0, 0, 1 / (2 * kKe)},
                            {0, 0, 0, 1 / (2 * kKe)}};
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(M(r, c), eq3[r][c], 1e-12) << r << "," << c;
}

TEST(FswMixerEffectiveness, CeaAllocationSplitsSymmetricPitchAndDifferentialYaw) {
  mixer::EffectivenessParams p{kKt, kL, 0.0, kKe, kKep};
  const mixer::Effectiveness B = mixer::effectiveness_matrix(p);
  mixer::Allocation M;
  ASSERT_TRUE(mixer::allocation_matrix(B, M));
  EXPECT_NEAR((B * M - Eigen::Matrix4d::Identity()).norm(), 0, 1e-12);
  // Pitch: delta_1 = -tau_y/(2 K_ep), delta_2 = +tau_y/(2 K_ep) => hinges h_1 = h_2 (symmetric).
  EXPECT_NEAR(M(mixer::kDelta1, mixer::kTauY), -1 / (2 * kKep), 1e-12);
  EXPECT_NEAR(M(mixer::kDelta2, mixer::kTauY), 1 / (2 * kKep), 1e-12);
  // Yaw: delta_1 = delta_2 = tau_z/(2 K_e) => hinges h_1 = -h_2 (differential).
  EXPECT_NEAR(M(mixer::kDelta1, mixer::kTauZ), 1 / (2 * kKe), 1e-12);
  EXPECT_NEAR(M(mixer::kDelta2, mixer::kTauZ), 1 / (2 * kKe), 1e-12);
  EXPECT_NEAR(M(mixer::kA1, mixer::kTauY), 0, 1e-15);
  // Rank deficient effectiveness (no pitch actuator at all) is refused.
  EXPECT_FALSE(mixer::allocation_matrix(mixer::effectiveness_matrix({kKt, kL, 0.0, kKe, 0.0}), M));
}

// ---- sign derivations from the MJCF geometry ------------------------------------------------

// A thrust excess at azimuth phi (from body x about the thrust axis) of either rotor must make
// +tau_y for phi = 0: the moment is e_r(phi) x n, n the thrust direction (hub z).
TEST(FswMixerGeometry, ThrustExcessAtPhaseZeroPitchesPositiveOnBothRotors) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  const std::vector<RotorRef> rotors = find_rotors(m.get());
  ASSERT_EQ(rotors.size(), 2u);
  for (const RotorRef& r : rotors) {
    const double* R = r.R_PR;  // rotor frame in the airframe (body) frame, row-major
    const double n[3] = {R[2], R[5], R[8]};  // hub z
    EXPECT_NEAR(n[2], -1.0, 1e-12) << "thrust along -z_B";
    for (double phi : {0.0, M_PI}) {
      const double e_r[3] = {R[0] * std::cos(phi) + R[1] * std::sin(phi),
                             R[3] * std::cos(phi) + R[4] * std::sin(phi),
                             R[6] * std::cos(phi) + R[7] * std::sin(phi)};
      double tau[3];
      mju_cross(tau, e_r, n);
      EXPECT_NEAR(tau[0], 0, 1e-12);
      EXPECT_NEAR(tau[1], phi == 0.0 ? 1.0 : -1.0, 1e-12) << "rotor " << r.index << " phi " << phi;
      EXPECT_NEAR(tau[2], 0, 1e-12);
    }
  }
  // The plugins' spin signs s_i (CCW rotor 1, CW rotor 2) are the model's.
  EXPECT_EQ(rotors[0].spin_sign, +1.0);
  EXPECT_EQ(rotors[1].spin_sign, -1.0);
}

// Elevon sign from the MJCF: a positive hinge angle swings the trailing edge along
// axis x r_te; the propwash (along +z_B) is turned that way and pushes the elevon the other
// way; the moment about the centre of mass (body origin) follows.
TEST(FswMixerGeometry, ElevonHingeSignsGiveThePapersDelta) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  const int airframe = require_id(m.get(), mjOBJ_BODY, "airframe");
  for (int j = 1; j <= 2; ++j) {
    const std::string e = "elevon" + std::to_string(j);
    const int body = require_id(m.get(), mjOBJ_BODY, e);
    ASSERT_EQ(m->body_parentid[body], airframe);
    const int joint = require_id(m.get(), mjOBJ_JOINT, e + "_hinge");
    const int geom = require_id(m.get(), mjOBJ_GEOM, e + "_geom");
    double R[9], axis_B[3], te_local[3], te_B[3], hinge_B[3];
    mju_quat2Mat(R, m->body_quat + 4 * body);
    mju_rotVecMat(axis_B, m->jnt_axis + 3 * joint, R);
    // Trailing edge: the far end of the elevon box from the hinge, along its chord (local z).
    mju_copy3(te_local, m->geom_pos + 3 * geom);
    te_local[2] += m->geom_size[3 * geom + 2];
    mju_rotVecMat(te_B, te_local, R);
    mju_copy3(hinge_B, m->body_pos + 3 * body);
    double te_motion[3], force[3], centre[3], tau[3];
    mju_cross(te_motion, axis_B, te_B);  // trailing-edge velocity per unit hinge rate
    mju_scl3(force, te_motion, -1.0);    // reaction of the deflected propwash
    for (int k = 0; k < 3; ++k) centre[k] = hinge_B[k] + 0.5 * te_B[k];  // mid-chord
    mju_cross(tau, centre, force);
    EXPECT_GT(te_motion[0], 0) << e << ": +hinge moves the trailing edge towards +x";
    EXPECT_LT(tau[1], 0) << e << ": +hinge pitches negative";
    if (j == 1) EXPECT_GT(tau[2], 0) << "elevon 1: +hinge yaws positive => h_1 = +delta_1";
    else EXPECT_LT(tau[2], 0) << "elevon 2: +hinge yaws negative => h_2 = -delta_2";
  }
}

// ---- SEA -----------------------------------------------------------------------------------

TEST(FswMixerSea, ReproducesDesiredWrenchThroughEquation2) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> C(0.4, 0.75), dC(-0.1, 0.1), a(-0.12, 0.12), del(-0.4, 0.4);
  std::uniform_real_distribution<double> ang(-50, 50);
  for (int trial = 0; trial < 2000; ++trial) {
    // A wrench inside the unsaturated region, from actuator values within their limits.
    const double c = C(rng), d = dC(rng), amp = a(rng), dl = del(rng);
    const double T1 = kKt * (c - d - kC0), T2 = kKt * (c + d - kC0);
    hsMixerInput in = input(T1 + T2, kL * (T2 - T1), 2 * kKa * amp, 2 * kKe * dl);
    in.rotor_angle[0] = ang(rng);
    in.rotor_angle[1] = ang(rng);
    const hsMixerOutput o = run(sea, in);
    const Wrench4 w = paper_wrench(o, kKa, 0.0);
    ASSERT_NEAR(w.f, in.thrust, 1e-9) << trial;
    ASSERT_NEAR(w.tx, in.torque[0], 1e-9) << trial;
    ASSERT_NEAR(w.ty, in.torque[1], 1e-9) << trial;
    ASSERT_NEAR(w.tz, in.torque[2], 1e-9) << trial;
    ASSERT_NEAR(o.allocated_thrust, in.thrust, 1e-9);
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(o.allocated_torque[k], in.torque[k], 1e-9);
    // eq. (3) term by term, and eq. (1) for the throttles.
    ASSERT_NEAR(o.nominal[0], kC0 + in.thrust / (2 * kKt) - in.torque[0] / (2 * kL * kKt), 1e-12);
    ASSERT_NEAR(o.nominal[1], kC0 + in.thrust / (2 * kKt) + in.torque[0] / (2 * kL * kKt), 1e-12);
    ASSERT_NEAR(o.amplitude[0], std::fabs(in.torque[1]) / (2 * kKa), 1e-12);
    ASSERT_EQ(o.amplitude[0], o.amplitude[1]);
    ASSERT_NEAR(o.deflection[0], in.torque[2] / (2 * kKe), 1e-12);
    ASSERT_EQ(o.deflection[0], o.deflection[1]);
    ASSERT_EQ(o.servo[0], o.deflection[0]);
    ASSERT_EQ(o.servo[1], -o.deflection[1]);
    const double s[2] = {+1, -1};
    for (int i = 0; i < 2; ++i)
      ASSERT_NEAR(o.throttle[i], o.nominal[i] + o.amplitude[i] * std::cos(in.rotor_angle[i] - o.phase[i] + s[i] * kGamma0Deg * kDeg), 1e-12);
    ASSERT_EQ(count_flags(o), 0) << trial;
  }
}

// phi = 0 for +tau_y (thrust excess at +x), pi for -tau_y, amplitude 0 for none.
TEST(FswMixerSea, PhaseSelectedBySignOfPitchTorque) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  const hsMixerOutput up = run(sea, input(22, 0, +0.3, 0));
  const hsMixerOutput down = run(sea, input(22, 0, -0.3, 0));
  const hsMixerOutput none = run(sea, input(22, 0, 0, 0));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(up.phase[i], 0.0);
    EXPECT_NEAR(up.amplitude[i], 0.3 / (2 * kKa), 1e-12);
    EXPECT_DOUBLE_EQ(down.phase[i], M_PI);
    EXPECT_NEAR(down.amplitude[i], 0.3 / (2 * kKa), 1e-12);
    EXPECT_EQ(none.amplitude[i], 0.0);
  }
  EXPECT_NEAR(up.allocated_torque[1], 0.3, 1e-12);
  EXPECT_NEAR(down.allocated_torque[1], -0.3, 1e-12);
}

// Over a revolution the throttle peaks at theta = phi - s_i gamma0: ahead of phi against the
// rotation, so that the blades' lag (s_i gamma0, along the rotation) lands the thrust excess
// at phi. Spin signs from the model; mean = C_i, first harmonic = A_i.
TEST(FswMixerSea, LagCompensationSignFollowsRotationDirection) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  const std::vector<RotorRef> rotors = find_rotors(m.get());
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  const int n = 3600;
  for (double ty : {+0.4, -0.4}) {
    const hsMixerInput in = input(22, 0.1, ty, 0);
    const hsMixerOutput o = run(sea, in);
    for (int i = 0; i < 2; ++i) {
      const std::vector<double> u = revolution(sea, in, i, n);
      double mean = 0, c1 = 0, s1 = 0;
      int peak = 0;
      for (int k = 0; k < n; ++k) {
        const double th = 2 * M_PI * k / n;
        mean += u[k] / n;
        c1 += 2 * u[k] * std::cos(th) / n;
        s1 += 2 * u[k] * std::sin(th) / n;
        if (u[k] > u[peak]) peak = k;
      }
      const double s = rotors[i].spin_sign;
      const double expected_peak = o.phase[i] - s * kGamma0Deg * kDeg;
      EXPECT_NEAR(wrap(2 * M_PI * peak / n - expected_peak), 0, 2 * M_PI / n + 1e-9)
          << "rotor " << i + 1 << " tau_y " << ty;
      EXPECT_NEAR(wrap(std::atan2(s1, c1) - expected_peak), 0, 1e-9);
      EXPECT_NEAR(wrap(std::atan2(s1, c1) + s * kGamma0Deg * kDeg - (ty > 0 ? 0.0 : M_PI)), 0, 1e-9)
          << "with the lag the thrust excess is at +x for +tau_y, -x for -tau_y";
      EXPECT_NEAR(mean, o.nominal[i], 1e-12);
      EXPECT_NEAR(std::hypot(c1, s1), o.amplitude[i], 1e-12);
    }
  }
}

TEST(FswMixerSea, AmplitudeHeadroomKeepsThrottleInRangeOverTheRevolution) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> f(-5, 70), tx(-8, 8), ty(-4, 4), tz(-1, 1), th(-20, 20);
  int clipped = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    hsMixerInput in = input(f(rng), tx(rng), ty(rng), tz(rng));
    in.rotor_angle[0] = th(rng);
    in.rotor_angle[1] = th(rng);
    const hsMixerOutput o = run(sea, in);
    for (int i = 0; i < 2; ++i) {
      ASSERT_GE(o.amplitude[i], 0.0);
      ASSERT_LE(o.amplitude[i], o.nominal[i] + 1e-12) << "A <= C";
      ASSERT_LE(o.amplitude[i], 1.0 - o.nominal[i] + 1e-12) << "A <= U_max - C";
      ASSERT_LE(o.amplitude[i], kAmax + 1e-12);
      ASSERT_GE(o.throttle[i], 0.0);
      ASSERT_LE(o.throttle[i], 1.0);
      ASSERT_LE(std::fabs(o.servo[i]), kElevonMaxDeg * kDeg + 1e-12);
    }
    clipped += o.torque_saturated_positive[1] + o.torque_saturated_negative[1];
  }
  EXPECT_GT(clipped, 500) << "the sample must exercise the headroom limit";
}

// Thrust yields at the top (to roll and pitch); roll is kept over pitch; yaw is independent.
TEST(FswMixerSea, SaturationPriorityThrustThenPitchYieldToRoll) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  // Near full thrust with some roll and pitch: collective drops, roll and pitch delivered.
  {
    const double f = 2 * kKt * (0.95 - kC0), tx = 2 * kL * kKt * 0.05, ty = 2 * kKa * 0.1;
    const hsMixerOutput o = run(sea, input(f, tx, ty, 0));
    EXPECT_EQ(o.thrust_saturated, +1);
    EXPECT_NEAR(o.allocated_torque[0], tx, 1e-9);
    EXPECT_NEAR(o.allocated_torque[1], ty, 1e-9);
    EXPECT_LT(o.allocated_thrust, f);
    EXPECT_NEAR(o.nominal[1] + o.amplitude[1], 1.0, 1e-12) << "uses the whole range";
    EXPECT_EQ(count_flags(o), 1);
  }
  // Low thrust, large roll and pitch: roll delivered in full, the amplitude takes what is left.
  {
    const double c = 0.35, d = 0.2, a = 0.18;  // C_1 = 0.15 leaves A <= 0.15 of the 0.18
    const double f = 2 * kKt * (c - kC0), tx = 2 * kL * kKt * d, ty = -2 * kKa * a;
    const hsMixerOutput o = run(sea, input(f, tx, ty, 0));
    EXPECT_EQ(o.thrust_saturated, 0);
    EXPECT_NEAR(o.allocated_torque[0], tx, 1e-9) << "roll kept";
    EXPECT_NEAR(o.amplitude[0], c - d, 1e-12) << "A = C_1, the headroom of the lower motor";
    EXPECT_GT(o.allocated_torque[1], ty) << "pitch reduced";
    EXPECT_EQ(o.torque_saturated_negative[1], 1);
    EXPECT_EQ(o.torque_saturated_positive[1], 0);
    EXPECT_EQ(count_flags(o), 1);
  }
  // Roll beyond the motors' range: reduced, flagged with its sign; the pitch gets nothing.
  {
    const double c = 0.5, d = -0.7;
    const hsMixerOutput o = run(sea, input(2 * kKt * (c - kC0), 2 * kL * kKt * d, 0.2, 0));
    EXPECT_NEAR(o.nominal[0], 1.0, 1e-12);
    EXPECT_NEAR(o.nominal[1], 0.0, 1e-12);
    EXPECT_EQ(o.torque_saturated_negative[0], 1);
    EXPECT_EQ(o.torque_saturated_positive[1], 1);
    EXPECT_EQ(o.amplitude[0], 0.0);
  }
  // Yaw beyond the elevon limit: only yaw flagged; pitch by the rotors is untouched.
  {
    const hsMixerOutput o = run(sea, input(22, 0, 0.3, 5.0));
    EXPECT_NEAR(o.servo[0], kElevonMaxDeg * kDeg, 1e-12);
    EXPECT_NEAR(o.servo[1], -kElevonMaxDeg * kDeg, 1e-12);
    EXPECT_EQ(o.torque_saturated_positive[2], 1);
    EXPECT_NEAR(o.allocated_torque[1], 0.3, 1e-12);
    EXPECT_EQ(count_flags(o), 1);
  }
}

// PX4 airmode off: thrust is never raised to make room; a negative demand clips at zero.
TEST(FswMixerSea, NoThrustIncreaseForAuthorityAtTheBottom) {
  PluginConfig cfg = sea_config();
  cfg["C0"] = 0.0;
  MixerPlugin sea = MixerPlugin::load("sea", cfg);
  const hsMixerOutput idle = run(sea, input(0, 0.5, 0.2, 0));
  EXPECT_EQ(idle.nominal[0], 0.0);
  EXPECT_EQ(idle.nominal[1], 0.0);
  EXPECT_EQ(idle.amplitude[0], 0.0);
  EXPECT_EQ(idle.throttle[0], 0.0);
  EXPECT_EQ(idle.thrust_saturated, 0);
  EXPECT_EQ(idle.torque_saturated_positive[0], 1);
  EXPECT_EQ(idle.torque_saturated_positive[1], 1);
  const hsMixerOutput negative = run(sea, input(-3, 0, 0, 0));
  EXPECT_EQ(negative.thrust_saturated, -1);
  EXPECT_EQ(negative.nominal[0], 0.0);
}

TEST(FswMixerSea, AmplitudeLimitAndDeadzone) {
  PluginConfig cfg = sea_config();
  cfg["A_deadzone"] = 0.01;
  MixerPlugin sea = MixerPlugin::load("sea", cfg);
  const hsMixerOutput tiny = run(sea, input(22, 0, 2 * kKa * 0.008, 0));
  EXPECT_EQ(tiny.amplitude[0], 0.0) << "below the deadzone";
  EXPECT_EQ(count_flags(tiny), 0) << "the deadzone is not saturation: the integrator may grow";
  const hsMixerOutput small = run(sea, input(22, 0, 2 * kKa * 0.012, 0));
  EXPECT_NEAR(small.amplitude[0], 0.012, 1e-12);
  const hsMixerOutput big = run(sea, input(22, 0, -2 * kKa * 0.3, 0));
  EXPECT_NEAR(big.amplitude[0], kAmax, 1e-12) << "A_max";
  EXPECT_EQ(big.torque_saturated_negative[1], 1);
}

// PULSAR: k = V_nominal / V_bat scales the amplitude (and optionally the nominal throttle),
// clamped to [1/k_max, k_max]; unknown voltage => no compensation.
TEST(FswMixerSea, BatteryCompensation) {
  PluginConfig cfg = sea_config();
  cfg["battery_comp_amplitude"] = 1;
  MixerPlugin amp_only = MixerPlugin::load("sea", cfg);
  cfg["battery_comp_nominal"] = 1;
  MixerPlugin both = MixerPlugin::load("sea", cfg);
  MixerPlugin none = MixerPlugin::load("sea", sea_config());

  const double f = 22, tx = 0.2, ty = 0.3, v = 0.9 * kVnom;
  const hsMixerOutput ref = run(none, input(f, tx, ty, 0, v));
  const hsMixerOutput a = run(amp_only, input(f, tx, ty, 0, v));
  const hsMixerOutput b = run(both, input(f, tx, ty, 0, v));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(a.amplitude[i], ref.amplitude[i] / 0.9, 1e-12);
    EXPECT_NEAR(a.nominal[i], ref.nominal[i], 1e-12);
    EXPECT_NEAR(b.amplitude[i], ref.amplitude[i] / 0.9, 1e-12);
    EXPECT_NEAR(b.nominal[i], ref.nominal[i] / 0.9, 1e-12);
  }
  // The delivered wrench (at nominal-voltage effectiveness) is the demand in all cases.
  for (const hsMixerOutput* o : {&ref, &a, &b}) {
    EXPECT_NEAR(o->allocated_thrust, f, 1e-9);
    EXPECT_NEAR(o->allocated_torque[1], ty, 1e-9);
  }
  // At nominal voltage and with no reading: identical to uncompensated.
  const hsMixerOutput at_nom = run(both, input(f, tx, ty, 0, kVnom));
  const hsMixerOutput unknown = run(both, input(f, tx, ty, 0, 0.0));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(at_nom.amplitude[i], ref.amplitude[i], 1e-12);
    EXPECT_EQ(unknown.amplitude[i], ref.amplitude[i]);
    EXPECT_EQ(unknown.nominal[i], ref.nominal[i]);
  }
  // Clamp: a sagging pack at 60 % of nominal is compensated by at most 1.3.
  const hsMixerOutput sag = run(amp_only, input(f, tx, ty, 0, 0.6 * kVnom));
  EXPECT_NEAR(sag.amplitude[0], ref.amplitude[0] * 1.3, 1e-12);
}

// ---- CEA -----------------------------------------------------------------------------------

TEST(FswMixerCea, ReproducesDesiredWrenchThroughTheEffectiveness) {
  MixerPlugin cea = MixerPlugin::load("cea", cea_config());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> C(0.4, 0.75), dC(-0.1, 0.1), p(-0.25, 0.25), y(-0.25, 0.25);
  for (int trial = 0; trial < 2000; ++trial) {
    const double c = C(rng), d = dC(rng), hp = p(rng), hy = y(rng);
    const double T1 = kKt * (c - d - kC0), T2 = kKt * (c + d - kC0);
    // Hinges h_1 = hp + hy, h_2 = hp - hy: pitch -K_ep (h_1 + h_2), yaw K_e (h_1 - h_2).
    const hsMixerInput in = input(T1 + T2, kL * (T2 - T1), -2 * kKep * hp, 2 * kKe * hy);
    const hsMixerOutput o = run(cea, in);
    const Wrench4 w = paper_wrench(o, 0.0, kKep);
    ASSERT_NEAR(w.f, in.thrust, 1e-9);
    ASSERT_NEAR(w.tx, in.torque[0], 1e-9);
    ASSERT_NEAR(w.ty, in.torque[1], 1e-9);
    ASSERT_NEAR(w.tz, in.torque[2], 1e-9);
    ASSERT_NEAR(o.servo[0], hp + hy, 1e-12);
    ASSERT_NEAR(o.servo[1], hp - hy, 1e-12);
    ASSERT_EQ(o.amplitude[0], 0.0);
    ASSERT_EQ(o.throttle[0], o.nominal[0]);
    ASSERT_EQ(count_flags(o), 0);
  }
}

TEST(FswMixerCea, PitchKeptOverYawAtTheDeflectionLimit) {
  MixerPlugin cea = MixerPlugin::load("cea", cea_config());
  const double h_max = kElevonMaxDeg * kDeg;
  for (double sp : {+1.0, -1.0}) {
    for (double sy : {+1.0, -1.0}) {
      // Pitch wants 0.4 of the 0.5236 rad, yaw wants 0.3: yaw gets the remaining 0.1236.
      const double ty = sp * 2 * kKep * 0.4, tz = sy * 2 * kKe * 0.3;
      const hsMixerOutput o = run(cea, input(22, 0, ty, tz));
      EXPECT_NEAR(o.allocated_torque[1], ty, 1e-9) << "pitch kept";
      EXPECT_NEAR(o.allocated_torque[2], sy * 2 * kKe * (h_max - 0.4), 1e-9) << "yaw reduced";
      EXPECT_NEAR(std::max(std::fabs(o.servo[0]), std::fabs(o.servo[1])), h_max, 1e-12);
      EXPECT_EQ(o.torque_saturated_positive[2], sy > 0);
      EXPECT_EQ(o.torque_saturated_negative[2], sy < 0);
      EXPECT_EQ(o.torque_saturated_positive[1] + o.torque_saturated_negative[1], 0);
      // Positive pitch demand = trailing edges towards -x (negative hinge angles).
      EXPECT_LT(sp * (o.servo[0] + o.servo[1]), 0);
    }
  }
  // Pitch alone beyond the limit: clipped, flagged; yaw then has nothing left.
  const hsMixerOutput o = run(cea, input(22, 0, -2 * kKep * 0.8, 0.1));
  EXPECT_NEAR(o.servo[0], h_max, 1e-12);
  EXPECT_NEAR(o.servo[1], h_max, 1e-12);
  EXPECT_EQ(o.torque_saturated_negative[1], 1);
  EXPECT_EQ(o.torque_saturated_positive[2], 1);
}

// The same demand through both mixers: identical thrust and roll commands.
TEST(FswMixerCea, SameThrustAndRollAsSea) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  MixerPlugin cea = MixerPlugin::load("cea", cea_config());
  const hsMixerInput in = input(25, -0.4, 0.2, 0.05);
  const hsMixerOutput s = run(sea, in), c = run(cea, in);
  EXPECT_EQ(s.nominal[0], c.nominal[0]);
  EXPECT_EQ(s.nominal[1], c.nominal[1]);
  EXPECT_NEAR(s.deflection[0] + s.deflection[1], c.deflection[0] + c.deflection[1], 1e-12)
      << "the same yaw";
}

// ---- both: flags = what could not be allocated --------------------------------------------

TEST(FswMixer, SaturationFlagsMatchUnallocatedDemand) {
  for (const char* name : {"sea", "cea"}) {
    MixerPlugin p = MixerPlugin::load(name, std::string(name) == "sea" ? sea_config() : cea_config());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> f(-5, 70), tx(-8, 8), ty(-3, 3), tz(-1, 1);
    int flagged[4] = {0, 0, 0, 0};
    for (int trial = 0; trial < 5000; ++trial) {
      const hsMixerInput in = input(f(rng), tx(rng), ty(rng), tz(rng));
      const hsMixerOutput o = run(p, in);
      const double tol = 1e-9;
      const double df = in.thrust - o.allocated_thrust;
      ASSERT_EQ(o.thrust_saturated, (df > tol) - (df < -tol)) << name << " " << trial;
      flagged[0] += o.thrust_saturated != 0;
      for (int k = 0; k < 3; ++k) {
        const double un = in.torque[k] - o.allocated_torque[k];
        ASSERT_EQ(o.torque_saturated_positive[k], un > tol ? 1 : 0) << name << " axis " << k << " " << trial;
        ASSERT_EQ(o.torque_saturated_negative[k], un < -tol ? 1 : 0) << name << " axis " << k << " " << trial;
        flagged[k + 1] += o.torque_saturated_positive[k] + o.torque_saturated_negative[k];
        // Never more than demanded, never the wrong direction.
        ASSERT_GE(o.allocated_torque[k] * in.torque[k], -1e-12);
        ASSERT_LE(std::fabs(o.allocated_torque[k]), std::fabs(in.torque[k]) + 1e-9);
      }
    }
    for (int k = 0; k < 4; ++k) EXPECT_GT(flagged[k], 50) << name << ": every flag exercised, " << k;
  }
}

// The 1 kHz tick through the ABI never touches the heap (DESIGN §3), in either plugin.
TEST(FswMixer, StepDoesNotAllocate) {
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  for (const char* name : {"sea", "cea"}) {
    MixerPlugin p = MixerPlugin::load(name, std::string(name) == "sea" ? sea_config() : cea_config());
    hsMixerInput in = input(22, 0.3, -0.4, 0.2, 0.9 * kVnom);
    hsMixerOutput out;
    double sink = 0;
    test::CountAllocations count;
    for (int k = 0; k < 10000; ++k) {
      in.rotor_angle[0] = 0.01 * k;
      in.rotor_angle[1] = -0.01 * k;
      in.torque[2] = 2.0 * std::sin(0.001 * k);  // in and out of saturation
      p.step(in, out);
      sink += out.throttle[0];
    }
    count.stop();
    EXPECT_EQ(count.counts().total(), 0u) << name;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

// A NaN from a broken controller never reaches the ESCs or servos.
TEST(FswMixer, NonFiniteDemandIsTreatedAsZero) {
  MixerPlugin sea = MixerPlugin::load("sea", sea_config());
  hsMixerInput in = input(22, std::nan(""), 0.3, INFINITY);
  in.rotor_angle[1] = std::nan("");
  const hsMixerOutput o = run(sea, in);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(std::isfinite(o.throttle[i]));
    EXPECT_TRUE(std::isfinite(o.servo[i]));
  }
  EXPECT_EQ(o.nominal[0], o.nominal[1]) << "no roll";
  EXPECT_EQ(o.servo[0], 0.0) << "no yaw";
  EXPECT_GT(o.amplitude[0], 0.0) << "the finite pitch demand is still served";
}

// ---- plugin loading -----------------------------------------------------------------------

TEST(FswPlugin, LoadsBothMixersByName) {
  for (const char* name : {"sea", "cea"}) {
    MixerPlugin p = MixerPlugin::load(name, std::string(name) == "sea" ? sea_config() : cea_config());
    EXPECT_EQ(p.name(), name);
    EXPECT_EQ(p.library_path().filename(), mixer_library_file_name(name));
    EXPECT_EQ(p.library_path().parent_path(), default_plugin_dir());
    EXPECT_EQ(p.descriptor().abi_version, HS_PLUGIN_ABI_VERSION);
    EXPECT_FALSE(p.config_keys().empty());
  }
  const std::vector<std::string> available = available_mixer_plugins({default_plugin_dir()});
  EXPECT_EQ(available, (std::vector<std::string>{"cea", "sea"})) << "test fixtures are not listed";
}

TEST(FswPlugin, ConfigKeysWithoutCreating) {
  const std::vector<std::string> sea = mixer_plugin_config_keys("sea");
  EXPECT_EQ(sea.size(), sea_config().size());
  for (const auto& k : sea) EXPECT_TRUE(sea_config().count(k)) << k;
  const std::vector<std::string> cea = mixer_plugin_config_keys("cea");
  EXPECT_EQ(cea.size(), cea_config().size());
  for (const auto& k : cea) EXPECT_TRUE(cea_config().count(k)) << k;
  EXPECT_NE(error_of([] { mixer_plugin_config_keys("nope"); }).find("available: cea, sea"), std::string::npos);
}

// The bundled mjcf/mixer.xml (via hong_he.xml) configures both plugins completely.
TEST(FswPlugin, BundledModelConfiguresBothMixers) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  const PluginConfig all = plugin_config_from_model(m.get(), "mixer.");
  if (all.empty()) GTEST_SKIP() << "hong_he.xml carries no mixer.* parameters yet";
  for (const char* name : {"sea", "cea"}) {
    PluginConfig cfg;
    for (const auto& k : mixer_plugin_config_keys(name)) {
      ASSERT_TRUE(all.count(k)) << name << ": mixer." << k << " missing in the model";
      cfg[k] = all.at(k);
    }
    MixerPlugin p = MixerPlugin::load(name, cfg);
    const hsMixerOutput o = run(p, input(2 * 11.0, 0, 0, 0));
    EXPECT_GT(o.nominal[0], 0.3) << name;
    EXPECT_LT(o.nominal[0], 0.8) << name;
    EXPECT_EQ(count_flags(o), 0) << name;
  }
}

TEST(FswPlugin, UnknownNameListsAvailablePlugins) {
  const std::string e = error_of([] { MixerPlugin::load("swash", {}); });
  EXPECT_NE(e.find("unknown mixer plugin 'swash'"), std::string::npos) << e;
  EXPECT_NE(e.find("libhongsim_mixer_swash.so"), std::string::npos) << e;
  EXPECT_NE(e.find("available: cea, sea"), std::string::npos) << e;
  const std::string bad = error_of([] { MixerPlugin::load("../sea", {}); });
  EXPECT_NE(bad.find("does not exist"), std::string::npos) << bad;
  const std::string empty = error_of([] { MixerPlugin::load("", {}); });
  EXPECT_NE(empty.find("available: cea, sea"), std::string::npos) << empty;
}

TEST(FswPlugin, MissingAndUnknownConfigKeysAreNamed) {
  PluginConfig cfg = sea_config();
  cfg.erase("K_a");
  cfg.erase("L");
  std::string e = error_of([&] { MixerPlugin::load("sea", cfg); });
  EXPECT_NE(e.find("mixer plugin 'sea': missing config keys: L, K_a;"), std::string::npos) << e;
  EXPECT_NE(e.find("it takes: K_t, C0, L, K_a, gamma0_deg"), std::string::npos) << e;
  cfg = sea_config();
  cfg["K_e_pitch"] = 0.4;  // a CEA key
  e = error_of([&] { MixerPlugin::load("sea", cfg); });
  EXPECT_NE(e.find("unknown config keys: K_e_pitch"), std::string::npos) << e;
  EXPECT_EQ(e.find("missing"), std::string::npos) << e;
}

TEST(FswPlugin, InvalidValuesAreReportedByThePlugin) {
  PluginConfig cfg = sea_config();
  cfg["K_t"] = -1;
  cfg["battery_comp_nominal"] = 0.5;
  const std::string e = error_of([&] { MixerPlugin::load("sea", cfg); });
  EXPECT_NE(e.find("mixer plugin 'sea' rejected its configuration: sea: K_t = -1 is out of range (0, 1000]"),
            std::string::npos) << e;
  EXPECT_NE(e.find("battery_comp_nominal = 0.5 must be 0 or 1"), std::string::npos) << e;
  cfg = sea_config();
  cfg["A_deadzone"] = 0.09;
  cfg["A_max"] = 0.05;
  EXPECT_NE(error_of([&] { MixerPlugin::load("sea", cfg); }).find("A_deadzone must be below A_max"), std::string::npos);
}

TEST(FswPlugin, AbiVersionMismatchIsRefused) {
  const std::string e = error_of([] { MixerPlugin::load("bad_abi", {}, {fixture_dir()}); });
  EXPECT_NE(e.find("plugin ABI version " + std::to_string(HS_PLUGIN_ABI_VERSION + 998) +
                   ", this hongsim expects " + std::to_string(HS_PLUGIN_ABI_VERSION)),
            std::string::npos) << e;
}

TEST(FswPlugin, LibraryWithoutEntryPointIsRefused) {
  const std::string e = error_of([] { MixerPlugin::load("no_entry", {}, {fixture_dir()}); });
  EXPECT_NE(e.find("is not a hongsim plugin: it does not export hongsim_plugin()"), std::string::npos) << e;
  // An extra search directory is searched first; available lists it too.
  const std::vector<std::string> all = available_mixer_plugins(plugin_search_dirs({fixture_dir()}));
  EXPECT_EQ(all, (std::vector<std::string>{"bad_abi", "cea", "no_entry", "sea"}));
}

TEST(FswPlugin, LoadsByPathAndMovesAndResets) {
  const fs::path path = default_plugin_dir() / mixer_library_file_name("cea");
  MixerPlugin a = MixerPlugin::load(path.string(), cea_config());
  EXPECT_EQ(a.name(), "cea");
  const hsMixerInput in = input(22, 0.1, 0.2, 0.05);
  const hsMixerOutput before = run(a, in);
  MixerPlugin b = std::move(a);
  b.reset();
  const hsMixerOutput after = run(b, in);
  EXPECT_TRUE(same(before, after)) << "stateless and deterministic";
  MixerPlugin c = MixerPlugin::load("sea", sea_config());
  c = std::move(b);  // destroys the SEA instance, takes over the CEA one
  EXPECT_EQ(c.name(), "cea");
  const hsMixerOutput moved = run(c, in);
  EXPECT_TRUE(same(before, moved));
}

TEST(FswPlugin, ConfigFromModelCustomNumerics) {
  const fs::path file = fs::temp_directory_path() / ("hongsim_plugin_cfg_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << "<mujoco><custom>"
                         "<numeric name=\"mixer.K_t\" data=\"36\"/>"
                         "<numeric name=\"mixer.L\" data=\"0.26\"/>"
                         "<numeric name=\"other.K_t\" data=\"1\"/>"
                         "</custom><worldbody/></mujoco>";
  char err[512] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, err, sizeof err);
  fs::remove(file);
  ASSERT_NE(m, nullptr) << err;
  const PluginConfig cfg = plugin_config_from_model(m, "mixer.");
  mj_deleteModel(m);
  EXPECT_EQ(cfg, (PluginConfig{{"K_t", 36.0}, {"L", 0.26}}));
}

}  // namespace
}  // namespace hongsim
