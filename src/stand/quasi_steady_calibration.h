#pragma once
// The quasi_steady rotor (physics/quasi_steady_rotor.h) calibrated against the blade-resolved
// stand, by the stand itself (DESIGN §10: "calibrated from a stand result, never tuned"):
//  - thrust and torque maps k_T(J), k_Q(J): least squares over every throttle and axial inflow
//    the sweep measured in still air (T / w^2, Q / w^2 against J = v / (w R));
//  - thrust loss and torque rise with the moment: through the origin in |M|^2 over the
//    amplitude sweep in the mixer's working range (A <= linear_max_amplitude), per throttle;
//  - the moment's lag: the time constant of the collective lead-lag mode (the linearization
//    with aerodynamics and motor), per throttle;
//  - the cyclic gain and phase, torque phasor to moment: the reduced rotor on the same stand
//    (same law, encoder, ESC and motor) with gain 1 and phase 0 measures K_a and gamma0 of
//    everything upstream; gain and phase are the blade-resolved ones divided by that (two
//    passes: the speed and the thrust loss move a little with the gain); then the inflow
//    terms, through the origin in J, from the remaining differences in inflow.
// Then the reduced rotor is measured at every calibrated point (the check), and in still air
// at half its step with the same calibration (what the larger step costs).
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "physics/quasi_steady_rotor.h"
#include "stand/stand_sweep.h"

namespace hongsim {

struct QuasiSteadyPoint {
  double throttle, v_axial_m_s;
  double thrust_blade_n, speed_blade_rad_s, k_a_blade_n_m, gamma0_blade_deg;  // the sweep's
  double thrust_n, speed_rad_s, k_a_n_m, gamma0_deg;                          // the reduced rotor's
};

struct QuasiSteadyCalibration {
  QuasiSteadyRotorParams params;
  double timestep_s;
  std::vector<QuasiSteadyPoint> check;          // every throttle and inflow, at timestep_s
  double half_timestep_s;
  std::vector<QuasiSteadyPoint> check_half_dt;  // still air, at half the step
};

// K_a and gamma0 of a rotor on the stand at one throttle and inflow, as the sweep measures
// them in inflow: A 0.05 and 0.10 at phi 0, four phases at 0.05; and the A = 0 point.
struct StandCyclic { double k_a, gamma0_deg; StandMeasurement still; };
StandCyclic measure_stand_cyclic(StandRig& rig, double throttle, double v_axial, double spin_sign);

QuasiSteadyCalibration calibrate_quasi_steady(const StandSweepResult& r, const StandSweepOptions& o);

// stand.json's "quasi_steady" block (read back by sim/quasi_steady_model.h).
nlohmann::json quasi_steady_json(const QuasiSteadyCalibration& c);

}  // namespace hongsim
