// Motor/ESC averaged model: steady states against the analytic quadratic-load solution,
// exact-exponential electrics, current limiting, regeneration and torque signs.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "physics/motor_esc.h"

namespace hongsim {
namespace {

// Rotor-like load: k_Q of the hinged 0.379 m rotor (DESIGN 4.2); J = motor bell 3.7e-5 plus
// hub and blades (order of magnitude, only sets the mechanical time constant ~40 ms).
constexpr double kLoadKq = 8.0e-7;
constexpr double kShaftInertia = 2.0e-4;
constexpr double kBusV = 25.2;

struct SpinResult {
  double omega_rad_s;
  double current_a;
  double battery_current_a;
};

// Motor driving J·dω/dt = τ − k_Q·ω|ω|, semi-implicit (current first, then speed). The
// discrete fixed point coincides with the continuous steady state for any dt.
SpinResult spin_up(const MotorEscParams& p, double throttle, double dt, double duration_s) {
  MotorState s;
  double omega = 0.0;
  MotorEscOutput out{};
  const int n = static_cast<int>(std::lround(duration_s / dt));
  for (int k = 0; k < n; ++k) {
    out = motor_esc_step(p, s, throttle, kBusV, omega, dt);
    omega += dt * (out.shaft_torque_n_m - kLoadKq * omega * std::abs(omega)) / kShaftInertia;
  }
  return {omega, s.current_a, out.battery_current_a};
}

TEST(PhysicsMotorEsc, BackEmfConstantFromKv) {
  MotorEscParams p;
  EXPECT_NEAR(p.back_emf_v_s_per_rad(), 60.0 / (2.0 * M_PI * 450.0), 1e-15);
  EXPECT_NEAR(p.torque_n_m_per_a(), 0.02122, 1e-5);  // paper: K_t ≈ 0.021 N m/A
}

TEST(PhysicsMotorEsc, SteadyStateMatchesAnalyticQuadratic) {
  MotorEscParams p;
  p.validate();
  for (double throttle : {0.3, 0.5, 0.8, 1.0}) {
    const SpinResult r = spin_up(p, throttle, 1e-4, 3.0);
    const double omega_ref = motor_steady_speed(p, throttle, kBusV, kLoadKq);
    const double i_ref = motor_steady_current(p, throttle, kBusV, kLoadKq);
    ASSERT_GT(omega_ref, 100.0);
    EXPECT_NEAR(r.omega_rad_s / omega_ref, 1.0, 1e-6) << "throttle " << throttle;
    EXPECT_NEAR(r.current_a / i_ref, 1.0, 1e-6) << "throttle " << throttle;
    EXPECT_NEAR(r.battery_current_a / (throttle * i_ref), 1.0, 1e-6);
    // Torque balance at the analytic point: K_t (i − I0) = k_Q ω².
    EXPECT_NEAR(p.torque_n_m_per_a() * (i_ref - p.no_load_current_a) / (kLoadKq * omega_ref * omega_ref),
                1.0, 1e-12);
  }
}

TEST(PhysicsMotorEsc, HoverOperatingPointIsPlausible) {
  // 11 N per rotor at k_T = 3.9e-5 (DESIGN 4.2) needs ω ≈ 531 rad/s; the paper hovers at
  // 12 A total, i.e. ~6 A from the battery per rotor.
  MotorEscParams p;
  const double omega_hover = std::sqrt(11.0 / 3.9e-5);
  double lo = 0.0, hi = 1.0;  // bisection on throttle
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (motor_steady_speed(p, mid, kBusV, kLoadKq) < omega_hover ? lo : hi) = mid;
  }
  const double i_motor = motor_steady_current(p, lo, kBusV, kLoadKq);
  EXPECT_NEAR(lo * i_motor, 5.6, 1.0);
}

TEST(PhysicsMotorEsc, ExactExponentialStepIsIndependentOfDt) {
  MotorEscParams p;
  // Inputs held constant: one 1 ms step equals 1000 steps of 1 µs (composition of exact
  // exponentials), even though 1 ms is three electrical time constants L/R.
  const double omega = 600.0, throttle = 0.7;
  MotorState one{2.0}, many{2.0};
  motor_esc_step(p, one, throttle, kBusV, omega, 1e-3);
  for (int k = 0; k < 1000; ++k) motor_esc_step(p, many, throttle, kBusV, omega, 1e-6);
  EXPECT_NEAR(one.current_a, many.current_a, 1e-9 * std::abs(one.current_a));
  // A step far longer than L/R lands on the steady current, no overshoot or instability.
  MotorState big{-30.0};
  motor_esc_step(p, big, throttle, kBusV, omega, 1.0);
  EXPECT_NEAR(big.current_a, (throttle * kBusV - p.back_emf_v_s_per_rad() * omega) / p.resistance_ohm,
              1e-9);
  // Coupled spin-up reaches the same steady state for dt from 10 µs to 1 ms.
  const double omega_ref = motor_steady_speed(p, 0.6, kBusV, kLoadKq);
  for (double dt : {1e-5, 1e-4, 1e-3}) {
    EXPECT_NEAR(spin_up(p, 0.6, dt, 3.0).omega_rad_s / omega_ref, 1.0, 1e-6) << "dt " << dt;
  }
}

TEST(PhysicsMotorEsc, QuasiStaticElectricsWithZeroInductance) {
  MotorEscParams p;
  p.inductance_h = 0.0;
  p.validate();
  MotorState s{7.0};
  motor_esc_step(p, s, 0.4, kBusV, 300.0, 1e-4);
  EXPECT_NEAR(s.current_a, (0.4 * kBusV - p.back_emf_v_s_per_rad() * 300.0) / p.resistance_ohm, 1e-12);
}

TEST(PhysicsMotorEsc, CurrentLimitRespected) {
  MotorEscParams p;
  MotorState s;
  // Stalled rotor at full throttle: 25.2 V / 0.12 Ω = 210 A unlimited.
  for (int k = 0; k < 100; ++k) {
    const MotorEscOutput out = motor_esc_step(p, s, 1.0, kBusV, 0.0, 1e-4);
    EXPECT_LE(std::abs(s.current_a), p.current_limit_a);
    EXPECT_LE(out.shaft_torque_n_m, p.torque_n_m_per_a() * p.current_limit_a + 1e-15);
  }
  EXPECT_DOUBLE_EQ(s.current_a, p.current_limit_a);
  // Braking current is limited too.
  MotorState b;
  motor_esc_step(p, b, 0.0, kBusV, 900.0, 1e-2);
  EXPECT_DOUBLE_EQ(b.current_a, -p.current_limit_a);
  // Current-limited steady state: K_t (I_lim − I0) = k_Q ω².
  MotorEscParams lim = p;
  lim.current_limit_a = 20.0;
  const double omega_lim = motor_steady_speed(lim, 1.0, kBusV, kLoadKq);
  EXPECT_NEAR(omega_lim, std::sqrt(lim.torque_n_m_per_a() * (20.0 - 0.5) / kLoadKq), 1e-9);
  EXPECT_NEAR(spin_up(lim, 1.0, 1e-4, 3.0).omega_rad_s / omega_lim, 1.0, 1e-6);
  EXPECT_DOUBLE_EQ(motor_steady_current(lim, 1.0, kBusV, kLoadKq), 20.0);
}

TEST(PhysicsMotorEsc, RegenerativeBrakingSign) {
  // Throttle cut from a high speed: back-EMF 0.0212·800 = 17 V > 0.3·25.2 V, so the
  // synchronously rectified ESC drives current backwards: braking torque, charging current.
  MotorEscParams p;
  MotorState s{10.0};
  MotorEscOutput out{};
  for (int k = 0; k < 50; ++k) out = motor_esc_step(p, s, 0.3, kBusV, 800.0, 1e-4);
  EXPECT_LT(s.current_a, 0.0);
  EXPECT_LT(out.shaft_torque_n_m, 0.0);
  EXPECT_LT(out.battery_current_a, 0.0);
  EXPECT_DOUBLE_EQ(out.battery_current_a, 0.3 * s.current_a);
}

TEST(PhysicsMotorEsc, TorqueSign) {
  MotorEscParams p;
  const double k_t = p.torque_n_m_per_a();
  // Motoring: positive current, positive torque.
  MotorState s;
  const MotorEscOutput drive = motor_esc_step(p, s, 0.8, kBusV, 400.0, 1e-3);
  EXPECT_GT(s.current_a, 0.0);
  EXPECT_NEAR(drive.shaft_torque_n_m, k_t * (s.current_a - p.no_load_current_a), 1e-12);
  // At zero steady current (throttle·V = K_e·ω) only the no-load torque is left: it
  // opposes the rotation.
  MotorState z;
  const MotorEscOutput coast =
      motor_esc_step(p, z, p.back_emf_v_s_per_rad() * 300.0 / kBusV, kBusV, 300.0, 1.0);
  EXPECT_NEAR(z.current_a, 0.0, 1e-12);
  EXPECT_NEAR(coast.shaft_torque_n_m, -k_t * p.no_load_current_a, 1e-12);
  // Spun backwards with throttle 0: generated current and friction both oppose ω < 0.
  MotorState back;
  const MotorEscOutput rev = motor_esc_step(p, back, 0.0, kBusV, -300.0, 1e-3);
  EXPECT_GT(back.current_a, 0.0);
  EXPECT_NEAR(rev.shaft_torque_n_m, k_t * (back.current_a + p.no_load_current_a), 1e-12);
  // The no-load torque is smooth through zero speed.
  MotorState slow;
  const MotorEscOutput creep = motor_esc_step(p, slow, 0.0, 0.0, 0.5, 1e-4);
  EXPECT_NEAR(creep.shaft_torque_n_m, k_t * (slow.current_a - p.no_load_current_a * std::tanh(0.5)),
              1e-15);
  MotorState rest;
  EXPECT_DOUBLE_EQ(motor_esc_step(p, rest, 0.0, kBusV, 0.0, 1e-4).shaft_torque_n_m, 0.0);
}

TEST(PhysicsMotorEsc, ThrottleClamped) {
  MotorEscParams p;
  MotorState a, b;
  motor_esc_step(p, a, 1.7, kBusV, 800.0, 1e-3);
  motor_esc_step(p, b, 1.0, kBusV, 800.0, 1e-3);
  EXPECT_DOUBLE_EQ(a.current_a, b.current_a);
  MotorState c, d;
  motor_esc_step(p, c, -0.5, kBusV, 100.0, 1e-3);
  motor_esc_step(p, d, 0.0, kBusV, 100.0, 1e-3);
  EXPECT_DOUBLE_EQ(c.current_a, d.current_a);
}

TEST(PhysicsMotorEsc, ValidateRejectsBadParameters) {
  MotorEscParams p;
  EXPECT_NO_THROW(p.validate());
  p.kv_rpm_per_v = -1.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kv_rpm_per_v = -1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(0, inf)"), std::string::npos) << e.what();
  }
  MotorEscParams q;
  q.resistance_ohm = 0.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  MotorEscParams r;
  r.no_load_current_a = 50.0;
  EXPECT_THROW(r.validate(), std::invalid_argument);
  MotorEscParams s;
  s.latency_s = std::nan("");
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hongsim
