#pragma once
// The virtual swashplateless test stand: one rotor on a 6-axis load cell (test_stand.xml),
// driven by the paper's cyclic throttle law from the AS5600 encoder at the 1 kHz mixer
// rate, measured as the authors calibrated their mixer: the load-cell wrench averaged over
// whole revolutions once the rotor has settled.
#include <optional>

#include "fsw/rate_timer.h"
#include "fsw/rotor_angle_estimator.h"
#include "physics/rotor_geometry.h"
#include "sensors/encoder.h"
#include "sim/environment.h"
#include "sim/simulation.h"

namespace hongsim {

struct StandPoint {
  double throttle = 0.5;     // C
  double amplitude = 0.0;    // A
  double phase_deg = 0.0;    // phi, commanded moment direction
  double gamma0_deg = 0.0;   // lag compensation applied by the law
  double v_axial_m_s = 0.0;  // axial inflow from the thrust side (wind tunnel / climb)
  double v_inplane_m_s = 0.0;  // in-plane inflow along the hub's x axis: the cross flow of a
                               // tail-sitter whose rotor meets the air at incidence
};

struct StandOptions {
  double settle_s = 0.3;     // after a change of A or phi, from the warm state
  double spin_up_s = 0.6;    // from rest to steady speed at a new C or inflow
  int revolutions = 20;      // averaging window, whole revolutions
  bool use_encoder = true;   // false: the law sees the true rotor angle (sensor-free study)
  double mixer_rate_hz = 1000;
};

struct StandMeasurement {
  double thrust_n;               // along the shaft, from the load cell
  double inplane_force_n;        // |force in the rotor plane|: the thrust vector's tilt
  double moment_R_n_m[2];        // in-plane moment of the rotor about its hub, rotor frame
  double moment_n_m;             // |moment_R|
  double thrust_azimuth_deg;     // where the disc carries more thrust: moment direction - 90 deg
  double shaft_torque_n_m;       // reaction torque about the thrust axis
  double speed_rad_s;            // mean rotor speed
  double motor_current_a;        // mean
  double battery_current_a;      // mean
  double hinge_peak_deg;         // largest |hinge angle| seen in the window
  double hinge_swing_deg;        // half the peak-to-peak hinge angle of blade 1
};

class StandRig {
 public:
  explicit StandRig(ModelPtr model, StandOptions options = {});

  StandMeasurement measure(const StandPoint& p);

  // Time-resolved driving, for stand logs (gap/stand_log.h) where measure()'s revolution
  // averages are not enough. begin() restores the warm state at p's throttle and inflow (the
  // one measure() uses: spun up for options().spin_up_s from rest, cached alike); then each
  // advance() is one physics step of the law at p, whose inflow is applied when it changes.
  void begin(const StandPoint& p);
  void advance(const StandPoint& p);
  // The wrench the rotor assembly exerts on the stand at the last step, as the load cell
  // reads it once tared at rest: world (= load-cell) axes, the moment about the load-cell site.
  struct LoadCellWrench { double force_W[3], torque_W[3]; };
  LoadCellWrench load_cell() const;
  // Turns the rotor (hub and blades) by delta_rad about its axis between two advance() calls,
  // speeds unchanged, the encoder and the law's estimate with it: how a replay puts the model's
  // rotor at a record's angle. The spinning rotor on the stand is axisymmetric, so nothing else
  // changes; the next step's kinematics follow from qpos.
  void shift_rotor_angle(double delta_rad);
  double rotor_angle_rad() const { return rotor_angle(); }  // true angle of blade 1, unwrapped
  double rotor_speed_rad_s() const;                         // true, positive in the spin direction
  double spin_sign() const { return rotor_.spin_sign; }     // +1: counter-clockwise seen from the thrust side
  double estimated_speed_rad_s() const { return estimator_.speed_rad_s(); }  // the law's, from the encoder
  double applied_throttle_command() const { return sim_.throttle(0); }  // what the law sent the ESC
  Simulation& simulation() { return sim_; }
  const StandOptions& options() const { return options_; }
  const RotorRef& rotor() const { return rotor_; }

 private:
  struct WarmState {
    double throttle, v_axial, v_inplane;
    DataPtr data;
    Encoder encoder;
    RotorAngleEstimator estimator;
    RateTimer mixer_timer;
  };
  void warm_up(double throttle, double v_axial, double v_inplane);
  void set_inflow(double v_axial, double v_inplane);  // the wind field of the inflow
  void step(const StandPoint& p);
  double rotor_angle() const;  // true angle of blade 1 about the thrust axis

  StandOptions options_;
  Simulation sim_;
  RotorRef rotor_;
  UniformWind wind_;
  Encoder encoder_;
  RotorAngleEstimator estimator_;
  RateTimer mixer_timer_;
  std::optional<WarmState> warm_;
  double inflow_axial_ = 0, inflow_inplane_ = 0;  // what the wind field holds
  int force_adr_, torque_adr_, site_;
  double tare_force_[3], tare_torque_[3];
};

}  // namespace hongsim
