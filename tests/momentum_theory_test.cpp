// Analytic check of the blade-element rotor against blade-element-momentum theory in hover.
//
// Rotor: the stand's rotor with an untwisted, constant-chord blade at a constant collective
// (geometric_pitch 0, collective_offset_deg = theta, chord_root = chord_tip = c), linear
// lift cl = a alpha (cl0 0, stall pushed to 25 deg with a 0.5 deg blend so the blend weight
// at |alpha| <= 12 deg is < exp(-26)), constant profile drag cd0 (cd2 0), no tip loss,
// uniform inflow (model 1), no ground effect. For that blade with root cutout x0 = r0/R,
// integrating dC_T = (sigma a / 2)(theta x^2 - lambda x) dx from x0 to 1 with uniform lambda:
//   C_T = (sigma a / 2) [theta (1 - x0^3)/3 - lambda (1 - x0^2)/2],   lambda = sqrt(C_T / 2)
// (the textbook C_T = (sigma a/2)(theta/3 - lambda/2) for x0 = 0), and the induced power
// C_Pi = lambda C_T, profile power C_P0 = (sigma cd0 / 8)(1 - x0^4).
//
// How the hub speed is held: a 1000 kg m^2 armature on the spin joint and the motor switched
// off (motor_esc.enabled 0). Unlike writing qvel every step, this leaves MuJoCo's
// integration untouched; the aerodynamic torque (~0.08 N m) then slows the rotor by
// Q t / I ~ 2e-5 rad/s over the run, 3e-8 of its speed (asserted below). The blade hinges
// are locked (lock_blade_hinges): with free skewed hinges the steady ~1.5 deg lag of the
// blades would change their pitch by about +-1 deg, which the rigid-blade theory does not have.
//
// Tolerances (derived offline by evaluating the closed form against the same blade-element
// sum the code makes: 10 midpoint elements on [r0, R], exact inflow angle, lift and drag
// resolved exactly), at theta = 8 deg, sigma = 0.0838, x0 = 0.184, lambda = 0.0497:
//   midpoint rule on the theta x^2 term: -(1-x0) h^2/12 of (1-x0^3)/3, h = 0.0816, amplified
//     by C_T being a difference of the theta and lambda terms:                    -0.28 % C_T
//   exact trigonometry (U^2 = (Omega r)^2 + v^2, cos phi, phi = atan(lambda/x) up to 0.27
//     rad at the root) instead of the small-angle forms:                            +0.19 % C_T
//   drag's thrust component (-D sin phi):                                           -0.04 % C_T
// The sum of magnitudes, 0.51 %, before the inflow feedback (which partly compensates: the
// resulting net difference is +0.10 %) gives tolerances of 0.6 % on C_T, 0.3 % on lambda
// (lambda ~ sqrt(C_T)) and 0.9 % -> 1 % on C_Pi (= lambda C_T). At theta = 12 deg the root
// inflow angle is larger: net +0.33 % on C_T; the same 0.6 % bound holds.
// Induced power against momentum theory T v0 is tighter: for the exact blade element
// Omega Q = T v + sum(D U) holds identically (each element's lift does work v dL cos phi),
// so the only approximation is the profile power's closed form, 0.4 % off the exact sum of
// 1/2 rho U^3 c cd0 dr, times P0/P <= 8 %: 0.03 % -> tolerance 0.1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/blade_element_rotor.h"
#include "physics/induced_inflow.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "stand/rotor_design.h"
#include "stand/stand_sweep.h"

namespace hongsim {
namespace {

constexpr double kChord = 0.025;        // m, constant
constexpr double kOmega = 550.0;        // rad/s, ~ the stand's hover speed
constexpr double kCd0 = 0.002;          // small profile drag (catalogue minimum)
constexpr double kHubArmature = 1e3;    // kg m^2: the hub speed cannot change
constexpr double kRunSeconds = 0.2;     // > 40 Pitt-Peters time constants (~5 ms), see below

struct HoverRun {
  double thrust_n, v0_m_s, shaft_torque_n_m, omega_rad_s;
  double rho, radius, root_radius, cl_alpha;
};

HoverRun run_hover(double theta_deg, int inflow_model) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  mjModel* mm = m.get();
  set_param(mm, "blade_element.geometric_pitch", {0.0});
  set_param(mm, "blade_element.collective_offset_deg", {theta_deg});
  set_param(mm, "blade_element.chord_root", {kChord});
  set_param(mm, "blade_element.chord_tip", {kChord});
  set_param(mm, "blade_element.tip_loss", {0});
  set_param(mm, "blade_element.cl0", {0.0});
  set_param(mm, "blade_element.cd0", {kCd0});
  set_param(mm, "blade_element.cd2", {0.0});
  set_param(mm, "blade_element.alpha_stall_deg", {25});
  set_param(mm, "blade_element.stall_width_deg", {0.5});
  set_param(mm, "induced_inflow.model", {static_cast<double>(inflow_model)});
  set_param(mm, "rotor_ground_effect.enabled", {0});
  set_param(mm, "motor_esc.enabled", {0});
  lock_blade_hinges(mm);
  const RotorRef rotor = find_rotors(mm).at(0);
  mm->dof_armature[rotor.spin_dof] = kHubArmature;

  HoverRun run{};
  run.rho = param(mm, "air.density");
  run.radius = param(mm, "blade_element.tip_radius");
  run.root_radius = param(mm, "blade_element.root_radius");
  run.cl_alpha = param(mm, "blade_element.cl_alpha");

  Simulation sim(std::move(m), "momentum theory");
  mjData* d = sim.data();
  d->qvel[rotor.spin_dof] = kOmega;
  const int steps = static_cast<int>(std::lround(kRunSeconds / sim.model()->opt.timestep));
  for (int k = 0; k < steps; ++k) sim.step();
  // One more half step so that the telemetry belongs to the state it is compared with.
  sim.step1();
  sim.apply_effects();
  const double* tel = sim.rotor_aero().telemetry(d, 0);
  run.thrust_n = tel[RotorAeroTelemetry::kThrust];
  run.v0_m_s = tel[RotorAeroTelemetry::kInflowV0];
  run.shaft_torque_n_m = tel[RotorAeroTelemetry::kShaftTorque];
  run.omega_rad_s = d->qvel[rotor.spin_dof];
  EXPECT_EQ(tel[RotorAeroTelemetry::kGroundFactor], 1.0);
  sim.step2();
  return run;
}

struct ClosedForm { double c_t, lambda, c_pi, c_p0; };

// Closed-form hover solution for constant chord and pitch, uniform inflow, root cutout x0.
ClosedForm closed_form(double theta_rad, double sigma, double a, double x0, double cd0) {
  const double k = sigma * a / 2;
  // 2 lambda^2 = k [theta (1 - x0^3)/3 - lambda (1 - x0^2)/2]
  const double qa = 2, qb = k * (1 - x0 * x0) / 2, qc = -k * theta_rad * (1 - x0 * x0 * x0) / 3;
  const double lambda = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const double c_t = 2 * lambda * lambda;
  return {c_t, lambda, lambda * c_t, sigma * cd0 / 8 * (1 - std::pow(x0, 4))};
}

void check_against_closed_form(double theta_deg) {
  SCOPED_TRACE("theta = " + std::to_string(theta_deg) + " deg");
  const HoverRun r = run_hover(theta_deg, 1);
  const double area = M_PI * r.radius * r.radius;
  const double tip = r.omega_rad_s * r.radius;
  const double sigma = 2 * kChord / (M_PI * r.radius);
  const double x0 = r.root_radius / r.radius;
  const ClosedForm cf = closed_form(theta_deg * M_PI / 180, sigma, r.cl_alpha, x0, kCd0);

  // The hub speed really was held.
  EXPECT_NEAR(r.omega_rad_s, kOmega, 1e-6 * kOmega);
  ASSERT_GT(r.thrust_n, 0.0);

  const double c_t = r.thrust_n / (r.rho * area * tip * tip);
  const double lambda = r.v0_m_s / tip;
  EXPECT_NEAR(c_t / cf.c_t, 1.0, 0.006) << "C_T BET " << c_t << " closed form " << cf.c_t;
  EXPECT_NEAR(lambda / cf.lambda, 1.0, 0.003) << "lambda BET " << lambda << " closed form " << cf.lambda;

  // The uniform inflow is momentum theory's hover induced velocity for the rotor's own
  // thrust: exact once the per-step Newton solve has converged (quadratically, from the
  // previous step's value).
  EXPECT_NEAR(r.v0_m_s, hover_induced_velocity(r.thrust_n, r.rho, r.radius), 1e-9 * r.v0_m_s);

  // Power: the aerodynamic shaft torque opposes the rotation (CCW rotor, torque about +n < 0).
  EXPECT_LT(r.shaft_torque_n_m, 0.0);
  const double power = std::fabs(r.shaft_torque_n_m) * r.omega_rad_s;
  const double p_scale = r.rho * area * tip * tip * tip;
  const double p_induced = power - cf.c_p0 * p_scale;
  EXPECT_NEAR(p_induced / (r.thrust_n * r.v0_m_s), 1.0, 0.001)
      << "BET induced power " << p_induced << " W vs T v0 " << r.thrust_n * r.v0_m_s << " W";
  EXPECT_NEAR(p_induced / (cf.c_pi * p_scale), 1.0, 0.01)
      << "BET induced power " << p_induced << " W vs closed form " << cf.c_pi * p_scale << " W";
  // Ideal figure of merit check of the same numbers: FM = P_ideal / P < 1.
  const double p_ideal = std::pow(r.thrust_n, 1.5) / std::sqrt(2 * r.rho * area);
  EXPECT_LT(p_ideal / power, 1.0);
  EXPECT_GT(p_ideal / power, 0.8);  // small cd0: the profile power is a few % of the total
}

TEST(MomentumTheory, UntwistedBladeMatchesClosedFormAt8Deg) { check_against_closed_form(8.0); }

TEST(MomentumTheory, UntwistedBladeMatchesClosedFormAt12Deg) { check_against_closed_form(12.0); }

TEST(MomentumTheory, ThrustScalesWithCollectiveAsTheoryPredicts) {
  // A different check of the same physics: the ratio T(12)/T(8) at equal speed, which
  // cancels sigma a and most of the discretisation error (both +0.1..+0.3 %).
  const HoverRun r8 = run_hover(8.0, 1), r12 = run_hover(12.0, 1);
  const double sigma = 2 * kChord / (M_PI * r8.radius), x0 = r8.root_radius / r8.radius;
  const ClosedForm c8 = closed_form(8 * M_PI / 180, sigma, r8.cl_alpha, x0, kCd0);
  const ClosedForm c12 = closed_form(12 * M_PI / 180, sigma, r8.cl_alpha, x0, kCd0);
  EXPECT_NEAR((r12.thrust_n / r8.thrust_n) / (c12.c_t / c8.c_t), 1.0, 0.006);
}

TEST(MomentumTheory, PittPetersConvergesToTheUniformInflowInHover) {
  // Pitt-Peters' uniform state obeys (8/3pi) dlambda0/dpsi = C_T - 2 V_T lambda0, whose
  // hover fixed point is momentum theory's 2 lambda0^2 = C_T: the quasi-static model 1
  // solution. Linearised decay rate (3pi/8)(4 lambda + (sigma a/4)(1 - x0^2)) ~ 0.36 per
  // radian of rotation -> time constant ~ 5 ms at 550 rad/s; after 0.2 s (40 time
  // constants) the remaining transient is e^-40.
  // Compared non-dimensionally (C_T, lambda, C_Q do not depend on the speed), with a
  // tolerance set by the one thing that is not steady: the held hub still decelerates,
  // d ln(Omega)/dt = Q/(I Omega) <= 3e-7 /s (theta 12 deg), so lambda0 = v0/(Omega R) drifts
  // and the dynamic model trails the quasi-static one by its time constant: 5 ms * 3e-7/s
  // = 1.6e-9 (measured: 1.2e-9). Tolerance 1e-8.
  for (double theta : {8.0, 12.0}) {
    const HoverRun uniform = run_hover(theta, 1), pitt_peters = run_hover(theta, 2);
    auto c_t = [](const HoverRun& r) {
      const double tip = r.omega_rad_s * r.radius;
      return r.thrust_n / (r.rho * M_PI * r.radius * r.radius * tip * tip);
    };
    auto lambda = [](const HoverRun& r) { return r.v0_m_s / (r.omega_rad_s * r.radius); };
    auto c_q = [](const HoverRun& r) {
      const double tip = r.omega_rad_s * r.radius;
      return r.shaft_torque_n_m / (r.rho * M_PI * r.radius * r.radius * tip * tip * r.radius);
    };
    EXPECT_NEAR(lambda(pitt_peters) / lambda(uniform), 1.0, 1e-8) << theta;
    EXPECT_NEAR(c_t(pitt_peters) / c_t(uniform), 1.0, 1e-8) << theta;
    EXPECT_NEAR(c_q(pitt_peters) / c_q(uniform), 1.0, 1e-8) << theta;
  }
}

}  // namespace
}  // namespace hongsim
