#pragma once
// `hongsim stand`: the test-stand campaign the paper's authors ran to calibrate their mixer,
// on the virtual stand. Sweeps amplitude A, commanded phase phi, nominal throttle C and
// axial inflow, and the rotor at incidence; fits K_a and gamma0; linearizes the rotor for its modes;
// runs the dt convergence study. The results carry everything the hinge-dynamics validation
// report needs.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "stand/analytic_cyclic.h"
#include "stand/analytic_rotor.h"
#include "stand/rotor_modes.h"
#include "stand/stand_rig.h"

namespace hongsim {

struct StandSweepOptions {
  std::filesystem::path model = "";  // empty: the bundled test_stand.xml
  std::vector<std::filesystem::path> overlays;  // model overlays (sim/model_overlay.h), in order
  double hover_thrust_n = 11.0;      // per rotor: 2.25 kg * g / 2 (paper)
  std::vector<double> thrust_fractions{0.4, 0.7, 1.0, 1.25, 1.5};
  std::vector<double> amplitudes{0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.125, 0.15, 0.2, 0.25, 0.3};
  double linear_max_amplitude = 0.10;  // PULSAR caps A at 0.1: the mixer's working range
  double phase_amplitude = 0.05;       // A of the phase sweep
  int n_phases = 12;
  std::vector<double> inflows_m_s{0, 3, 6, 9};
  std::vector<double> inflow_amplitudes{0.05, 0.10};
  int inflow_phases = 4;
  // Incidence study at the highest thrust fraction: the air meets the shaft at incidence_deg,
  // as in the transition (-65 deg pitch at 9.6 m/s: 25 deg between flow and shaft).
  double incidence_speed_m_s = 9.6, incidence_deg = 25;
  std::vector<double> convergence_dts{4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5};
  StandOptions rig;
  bool quasi_steady = true;  // calibrate the quasi_steady rotor on the result
  int threads = 2;
  bool quiet = false;
};

struct AmplitudePoint { double amplitude; StandMeasurement m; };
struct PhasePoint { double phase_deg; StandMeasurement m; };

struct LinearFit { double slope, r2; };
// Least squares through the origin, r2 about the mean of y.
LinearFit fit_through_origin(const std::vector<double>& x, const std::vector<double>& y);

// gamma0 (deg) = spin-signed circular mean of (thrust azimuth - phi); residual RMS after it.
struct PhaseFit { double gamma0_deg, rms_deg; };
PhaseFit fit_phase(const std::vector<PhasePoint>& points, double spin_sign);

struct InflowResult { double v_axial, k_a, gamma0_deg, thrust_n, speed_rad_s, shaft_torque_n_m; };

// The cyclic at incidence against the same axial inflow without the in-plane part. Moments
// are taken relative to the A = 0 hub moment at the same inflow (the uncommanded one).
struct IncidenceResult {
  double throttle, speed_m_s, incidence_deg;
  double k_a, gamma0_deg;              // at incidence
  double k_a_axial, gamma0_axial_deg;  // axial component only
  double hub_moment_R_n_m[2];          // A = 0 at incidence, rotor frame
};

struct ThrottleResult {
  double thrust_fraction, throttle;
  std::vector<AmplitudePoint> amplitude_sweep;  // at phi = 0
  std::vector<PhasePoint> phase_sweep;          // at phase_amplitude
  LinearFit k_a;
  PhaseFit phase;
  std::vector<InflowResult> inflow;
  AnalyticCyclic analytic;  // the analytic model at the same throttle (stand/analytic_cyclic.h)
  const StandMeasurement& at_amplitude(double a) const;
};


struct ConvergencePoint { double dt, k_a, gamma0_deg; };

struct QuasiSteadyCalibration;  // stand/quasi_steady_calibration.h

struct StandSweepResult {
  double dt;
  double spin_sign;
  StandMeasurement hover;
  double hover_throttle;
  // The rotor's modes at every throttle (aerodynamics and motor, hinges without their dry
  // friction, which a linearization cannot hold), and at hover the mechanics alone and the
  // hinges with friction.
  std::vector<RotorModes> modes;
  // The analytic model's mechanics at the hover speed (stand/analytic_rotor.h).
  AnalyticLagModes analytic_modes;
  StandMeasurement full_throttle;
  std::vector<ThrottleResult> throttles;
  std::vector<ConvergencePoint> convergence;
  double converged_dt;
  StandMeasurement locked_hinges;  // at hover, A = 0.1: the cyclic moment must vanish
  StandMeasurement zero_skew;
  IncidenceResult incidence;
  // The reduced rotor calibrated on this sweep (StandSweepOptions::quasi_steady).
  std::shared_ptr<const QuasiSteadyCalibration> quasi_steady;
};

StandSweepResult run_stand_sweep(const StandSweepOptions& options);

// Throttle giving `thrust_n` at A = 0, still air (secant on T ~ C^2).
double find_throttle_for_thrust(StandRig& rig, double thrust_n);

// The mode called `name` of a linearization (nullptr if it has none).
const RotorMode* find_mode(const RotorModes& modes, const std::string& name);
// The hover linearization with aerodynamics and motor (the first of StandSweepResult::modes).
const RotorModes& hover_modes(const StandSweepResult& r);

// The stand.json document (schema in the issue / docs/stand.md).
nlohmann::json stand_json(const StandSweepResult& r);

}  // namespace hongsim
