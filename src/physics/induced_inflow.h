#pragma once
// Induced inflow of one rotor from momentum theory.
//   uniform (quasi-static): C_T = 2 lambda0 V_T, solved each step;
//   Pitt-Peters dynamic inflow (uniform + first harmonics), nondimensional time psi = Omega t:
//     (8/3pi)   dlambda0/dpsi + 2 V_T lambda0 = C_T
//     (16/45pi) dlambda1/dpsi + (V/2) lambda1 = C_1
//   with V_T = sqrt(mu^2 + lambda^2), V = (mu^2 + lambda (lambda + lambda0)) / V_T and
//   lambda = lambda_climb + lambda0 (Peters & HaQuang 1988, axial/edgewise flow, no wake skew).
// The first-harmonic state is the linear inflow gradient: v(r, psi) = v0 + (r/R) w . e_r,
// with w pointing towards the side of the disc carrying more thrust (C_1 = thrust first
// moment / rho A (Omega R)^2 R, as a vector in the rotor plane). That is the feedback that
// limits a swashplateless rotor's cyclic moment (DESIGN §4.2).
namespace hongsim {

enum class InflowModel { kUniform = 1, kPittPeters = 2 };

struct InflowState {
  double v0_m_s;      // uniform induced velocity (out of ground effect), along -thrust
  double w_R[2];      // first-harmonic gradient at r = R, rotor frame x/y, m/s
};

struct RotorAirLoads {
  double thrust_n;          // along the thrust axis
  double moment1_R[2];      // thrust first moment sum(dT r e_r) in rotor frame, N m
  double climb_m_s;         // axial free-stream through the disc, positive = from the thrust side
  double edgewise_m_s;      // in-plane free-stream speed
};

// Advances the inflow state by dt. omega_rad_s is the rotor speed magnitude.
void advance_inflow(InflowModel model, double rho, double radius_m, double omega_rad_s,
                    const RotorAirLoads& loads, double dt, InflowState& state);

// Momentum-theory hover induced velocity sqrt(T / (2 rho A)) (tests, calibration).
double hover_induced_velocity(double thrust_n, double rho, double radius_m);

}  // namespace hongsim
