#pragma once
// The quasi_steady rotor (effect "quasi_steady_rotor"): each hub is a rigid spinning body
// (blades lumped into it, sim/quasi_steady_model.h) loaded with what the paper's mixer
// assumes a swashplateless rotor does, calibrated on the blade-resolved stand
// (stand/quasi_steady_calibration.h), never tuned:
//   thrust  T = k_T(J) w^2 (1 - c_T |M|^2),  shaft torque Q = k_Q(J) w^2 (1 + c_Q |M|^2),
//   with J = v / (w R) the axial inflow ratio (v: climb through the disc, less the induced
//   velocity that ground effect removes) and k(J) quadratic fits over the stand's throttles
//   and inflows;
//   cyclic moment M = m1 x n from the thrust's first moment m1 = K(w) (1 + K_J J)
//   R(s (gamma(w) + gamma_J J)) z, a fixed vector in the rotor plane, where z is the
//   once-per-revolution part of the motor's torque (amplitude, and the azimuth of blade 1 at
//   its peak), estimated by a harmonic (LMS) estimator whose time constant is the stand's
//   collective lead-lag mode: the first-order lag of the moment. The lag gamma turns m1 with
//   the spin s (m1 is a true vector: mirrored rotors mirror it; M, a pseudo-vector, is not).
// Demodulating the *applied* motor torque against the *true* rotor angle keeps everything
// upstream physical: the encoder and its delay, the mixer's estimate, the ESC's latency and
// lag and the motor's electrics act in this model as in the blade-resolved one; K and gamma
// are what the rotor adds from torque to moment, so the calibration divides out the rest.
// Induced velocity: uniform momentum theory (induced_inflow.h), for the slipstream and the
// ground effect. Named effect "rotor_thrust_loss" scales thrust and moment by 1 - fraction.
#include <mujoco/mujoco.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "physics/rotor_aero.h"
#include "sim/state_layout.h"

namespace hongsim {

struct QuasiSteadyRotorParams {
  std::vector<double> thrust_coeff{0, 0, 0};  // k_T(J) = c0 + c1 J + c2 J^2, N/(rad/s)^2
  std::vector<double> torque_coeff{0, 0, 0};  // k_Q(J), N m/(rad/s)^2
  // Tables over rotor speed (the stand's throttles in still air), linear, clamped at the ends.
  std::vector<double> speed_rad_s;
  std::vector<double> cyclic_gain;              // N m of moment per N m of 1/rev torque amplitude
  std::vector<double> cyclic_phase_deg;         // lag of the thrust's first moment behind the torque phasor, deg
  std::vector<double> cyclic_tau_s;             // first-order lag of the moment
  std::vector<double> thrust_loss_per_moment2;  // c_T, 1/(N m)^2
  std::vector<double> torque_rise_per_moment2;  // c_Q, 1/(N m)^2
  double cyclic_gain_per_J = 0, cyclic_phase_deg_per_J = 0;  // in axial inflow
  double mean_tau_s = 0.01;  // the estimator's mean-torque time constant (several revolutions)

  // Reads quasi_steady_rotor.* (throws naming a missing or inconsistent one).
  static QuasiSteadyRotorParams from_model(const mjModel* m);
  // The same from any source of numerics: values(name) returns those of "quasi_steady_rotor.<name>".
  static QuasiSteadyRotorParams from_numerics(const std::function<std::vector<double>(const std::string&)>& values);
  // The same as <custom> numerics, name -> values, for the generated MJCF.
  std::vector<std::pair<std::string, std::vector<double>>> numerics() const;
};

class QuasiSteadyRotor final : public RotorAero {
 public:
  QuasiSteadyRotor(const mjModel* m, StateLayout& layout);

  std::string_view name() const override { return "quasi_steady_rotor"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;

  const QuasiSteadyRotorParams& params() const { return p_; }
  // The estimator's state of one rotor: mean motor torque and its 1/rev phasor (rotor frame).
  struct TorqueHarmonic { double mean_n_m, phasor_R[2]; };
  TorqueHarmonic torque_harmonic(const mjData* d, int rotor) const;

 private:
  struct Tables { double gain, phase_rad, tau_s, c_thrust, c_torque; };
  Tables at_speed(double omega) const;

  QuasiSteadyRotorParams p_;
  std::vector<double> lift_factor_;  // per rotor: 1 - rotor_thrust_loss.fraction
  double rho_;
  bool ground_on_;
  double min_height_ratio_;
  int state_offset_;  // per rotor: v0, mean torque, phasor x, phasor y
  static constexpr int kState = 4;
};

}  // namespace hongsim
