#pragma once
// The flight-software host: PX4's module chain of the paper's Fig. 3 run by a multi-rate
// scheduler against simulated time (DESIGN §3):
//   IMU 1 kHz -> estimator (mocap 100 Hz, attitude 250 Hz) -> position control 100 Hz ->
//   attitude control 250 Hz -> rate control 1 kHz -> mixer plugin 1 kHz (SEA or CEA) ->
//   ESC throttles (DShot, latency in the motor_esc effect) and servo PWM (50 Hz, servo effect).
// Modules exchange plain structs (uORB-topic-like); only this host touches mjData, and only
// through sensor readings and the actuator inputs of Simulation.
#include <Eigen/Dense>

#include <array>
#include <map>
#include <optional>
#include <string>

#include "fsw/control/attitude_control.h"
#include "fsw/control/control_params.h"
#include "fsw/control/position_control.h"
#include "fsw/control/rate_control.h"
#include "fsw/control/transition_thrust.h"
#include "fsw/plugin_loader.h"
#include "fsw/rate_timer.h"
#include "fsw/rotor_angle_estimator.h"
#include "fsw/state_estimator.h"
#include "fsw/trajectory.h"
#include "sensors/encoder.h"
#include "sensors/imu.h"
#include "sim/simulation.h"

namespace hongsim {

struct FlightSoftwareConfig {
  control::ControlParams control = control::default_params();
  std::string mixer = "sea";
  PluginConfig mixer_config;           // merged model <custom> + scenario values
  double position_rate_hz = 100, attitude_rate_hz = 250, rate_loop_hz = 1000;
  EstimatorParams estimator;
  std::uint64_t seed = 1;
};

// What the flight software decided at its last ticks (for logs and plots).
struct FswTelemetry {
  Eigen::Vector3d sp_p_N{0, 0, 0};
  double sp_roll = 0, sp_pitch = 0, sp_yaw = 0;   // attitude setpoint, ZYX of R_NB
  double thrust_cmd = 0;                           // N
  Eigen::Vector3d tau_cmd_B{0, 0, 0};              // N m
  hsMixerOutput mixer{};
  bool landed = true;
};

class FlightSoftware {
 public:
  FlightSoftware(const Simulation& sim, const FlightSoftwareConfig& config, Trajectory trajectory);

  // Back to power-on: controllers, filters, sensors and the mixer; `t0` is the simulated
  // time of the flight's start (trajectory time 0).
  void reset(double t0);
  // One physics step, between mj_step1 and the effects: samples sensors and runs every
  // module that is due; writes ESC throttles and servo commands into the simulation.
  void step(Simulation& sim);

  const FswTelemetry& telemetry() const { return telemetry_; }
  const VehicleState& estimate() const { return estimator_.state(); }
  const TrajectorySetpoint& setpoint() const { return setpoint_; }
  double flight_time(double t) const { return t - t0_; }
  double hover_thrust_n() const { return mass_ * control::kOneG; }
  // The IMU as the rate loop last read it (PX4's vehicle_angular_velocity: the gyro minus the
  // converged turn-on bias, so an uncalibrated offset remains) and the raw accelerometer.
  const Eigen::Vector3d& gyro_B() const { return gyro_B_; }
  const Eigen::Vector3d& accel_B() const { return accel_B_; }

 private:
  void read_truth(const Simulation& sim, double t);
  void run_position(double t);
  void run_attitude();
  void run_rates_and_mixer(Simulation& sim, double t);

  FlightSoftwareConfig config_;
  Trajectory trajectory_;
  double mass_;
  Eigen::Matrix3d inertia_B_;
  int gyro_adr_, accel_adr_, airframe_body_;
  std::array<int, 2> spin_qpos_, spin_dof_;
  std::array<double, 2> spin_sign_;
  Imu imu_;
  std::array<Encoder, 2> encoders_;
  std::array<RotorAngleEstimator, 2> rotor_angle_;
  StateEstimator estimator_;
  control::PositionControl position_;
  control::AttitudeControl attitude_;
  control::RateControl rates_;
  control::TransitionThrust transition_thrust_;
  MixerPlugin mixer_;
  RateTimer imu_timer_, position_timer_, attitude_timer_, rate_timer_;
  Eigen::Vector3d rate_sp_B_{0, 0, 0};
  Eigen::Vector3d gyro_B_{0, 0, 0};
  Eigen::Vector3d accel_B_{0, 0, 0};
  Eigen::Vector3d gyro_bias_estimate_B_{0, 0, 0};  // turn-on bias, as a converged EKF knows it
  TrajectorySetpoint setpoint_;
  FswTelemetry telemetry_;
  double t0_ = 0;
  double start_altitude_ = 0;
};

}  // namespace hongsim
