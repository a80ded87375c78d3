#include "fsw/flight_software.h"

#include <algorithm>
#include <cmath>

#include "fsw/frames.h"
#include "physics/mass_error.h"
#include "physics/powertrain.h"
#include "physics/rotor_geometry.h"
#include "sensors/sensor_config.h"
#include "sim/model.h"

namespace hongsim {
namespace {

// Inertia of the whole vehicle about its centre of mass, in the airframe body axes, with
// the joints at qpos0 (rotors included, as they are part of the rigid vehicle for control).
Eigen::Matrix3d vehicle_inertia_B(const mjModel* m, int root) {
  DataPtr d(mj_makeData(m));
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * root);
  const Eigen::Vector3d c_W(d->subtree_com + 3 * root);
  Eigen::Matrix3d I_W = Eigen::Matrix3d::Zero();
  for (int b = 0; b < m->nbody; ++b) {
    int a = b;
    while (a != 0 && a != root) a = m->body_parentid[a];
    if (a != root) continue;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
    const Eigen::Vector3d diag(m->body_inertia + 3 * b);
    const Eigen::Vector3d r = Eigen::Vector3d(d->xipos + 3 * b) - c_W;
    I_W += R * diag.asDiagonal() * R.transpose() +
           m->body_mass[b] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return R_WB.transpose() * I_W * R_WB;
}

double tilt_cos(const Eigen::Quaterniond& q_NB) {
  // cos of the angle between the thrust axis (-z_B) and up (-z_N).
  return (q_NB * Eigen::Vector3d(0, 0, 1)).z();
}

}  // namespace

FlightSoftware::FlightSoftware(const Simulation& sim, const FlightSoftwareConfig& config, Trajectory trajectory)
    : config_(config),
      trajectory_(std::move(trajectory)),
      imu_(imu_params_from_model(sim.model()), config.seed),
      encoders_{Encoder(encoder_params_from_model(sim.model())), Encoder(encoder_params_from_model(sim.model()))},
      estimator_(config.estimator, config.seed + 1),
      position_(config.control.position, 1.0),
      attitude_(config.control.attitude),
      rates_(config.control.rate, config.rate_loop_hz, Eigen::Matrix3d::Identity()),
      transition_thrust_(config.control.position),
      mixer_(MixerPlugin::load(config.mixer, config.mixer_config)),
      imu_timer_(imu_.params().rate_hz),
      position_timer_(config.position_rate_hz),
      attitude_timer_(config.attitude_rate_hz),
      rate_timer_(config.rate_loop_hz) {
  const mjModel* m = sim.model();
  airframe_body_ = require_id(m, mjOBJ_BODY, "airframe");
  // The mass the flight software was configured with: a payload the model adds as
  // mass_error (physics/mass_error.h) is unknown to it, like com_offset.
  mass_ = m->body_subtreemass[airframe_body_] - mass_error_kg(m);
  inertia_B_ = vehicle_inertia_B(m, airframe_body_);
  position_.set_vehicle(mass_);
  rates_.set_inertia(inertia_B_);
  gyro_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_gyro")];
  accel_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "imu_accel")];
  const auto rotors = find_rotors(m);
  if (rotors.size() != 2) throw std::runtime_error("flight software: the model must have 2 rotors");
  for (int i = 0; i < 2; ++i) {
    spin_qpos_[i] = rotors[i].spin_qpos;
    spin_dof_[i] = rotors[i].spin_dof;
    spin_sign_[i] = rotors[i].spin_sign;
  }
}

void FlightSoftware::reset(double t0) {
  t0_ = t0;
  imu_.reset(config_.seed);
  for (auto& e : encoders_) e.reset();
  for (auto& r : rotor_angle_) r.reset();
  estimator_.reset(config_.seed + 1);
  position_.reset();
  attitude_.reset();
  rates_.reset();
  mixer_.reset();
  for (RateTimer* t : {&imu_timer_, &position_timer_, &attitude_timer_, &rate_timer_}) t->reset();
  rate_sp_B_.setZero();
  gyro_B_.setZero();
  accel_B_.setZero();
  gyro_bias_estimate_B_ = Eigen::Vector3d(imu_.gyro_bias());
  telemetry_ = FswTelemetry{};
  start_altitude_ = std::nan("");
  transition_thrust_.reset();
}

void FlightSoftware::read_truth(const Simulation& sim, double t) {
  const mjData* d = sim.data();
  const Eigen::Vector3d p_W(d->xpos + 3 * airframe_body_);
  const int dof = sim.model()->jnt_dofadr[sim.model()->body_jntadr[airframe_body_]];
  const Eigen::Vector3d v_W(d->qvel + dof);
  estimator_.record_truth(t, frames::ned_from_world(p_W), frames::ned_from_world(v_W),
                          frames::q_NB_from_world(d->xquat + 4 * airframe_body_));
  estimator_.update(t);
}

void FlightSoftware::run_position(double t) {
  const VehicleState& x = estimator_.state();
  setpoint_ = trajectory_.at(t - t0_);
  if (std::isnan(start_altitude_)) start_altitude_ = -x.p_N.z();
  const control::ThrustScale& scale = position_.thrust_scale();
  if (setpoint_.attitude_mode && !setpoint_.altitude_hold) {
    const double yaw = setpoint_.yaw;
    attitude_.set_attitude_setpoint(control::attitude_mode_setpoint(setpoint_.roll, setpoint_.pitch, yaw,
                                                                    setpoint_.manual_throttle, scale));
    return;
  }
  if (setpoint_.altitude_hold) {
    // Transition / fixed-wing flight: attitude commanded, thrust for altitude
    // (control/transition_thrust.h).
    const auto& g = config_.control.position;
    const double e_vz = g.MPC_Z_P * (setpoint_.p_N.z() - x.p_N.z()) - x.v_N.z();  // NED, + down
    const double f = transition_thrust_.update(e_vz, tilt_cos(x.q_NB), scale, 1.0 / config_.position_rate_hz);
    const Eigen::Quaterniond q_d = frames::quat_from_rpy(setpoint_.roll, setpoint_.pitch, setpoint_.yaw);
    attitude_.set_attitude_setpoint(q_d, f);
    return;
  }
  control::PositionState state;
  state.p_N = x.p_N;
  state.v_N = x.v_N;
  state.yaw = frames::euler_rpy(x.q_NB).z();
  control::TrajectorySetpoint sp;
  sp.p_N = setpoint_.p_N;
  sp.v_N = setpoint_.v_N;
  sp.a_N = setpoint_.a_N;
  sp.yaw = setpoint_.yaw;
  sp.yawspeed = setpoint_.yawspeed;
  position_.set_state(state);
  position_.set_setpoint(sp);
  position_.update(1.0 / config_.position_rate_hz);
  control::AttitudeSetpoint att = position_.attitude_setpoint();
  if (std::isfinite(setpoint_.thrust_limit_norm)) {
    att.thrust_N = std::min(att.thrust_N, scale.newtons(setpoint_.thrust_limit_norm));
    att.thrust_norm = scale.normalised(att.thrust_N);
  }
  attitude_.set_attitude_setpoint(att);
}

void FlightSoftware::run_attitude() {
  rate_sp_B_ = attitude_.update(estimator_.state().q_NB);
  const Eigen::Vector3d rpy = frames::euler_rpy(attitude_.setpoint().q_NB_d);
  telemetry_.sp_roll = rpy.x();
  telemetry_.sp_pitch = rpy.y();
  telemetry_.sp_yaw = rpy.z();
}

void FlightSoftware::run_rates_and_mixer(Simulation& sim, double t) {
  const VehicleState& x = estimator_.state();
  const double thrust = attitude_.thrust_N();
  // Land detector (PX4 style, simplified): low thrust near the start altitude.
  telemetry_.landed = thrust < 0.95 * hover_thrust_n() && std::fabs(x.v_N.z()) < 0.2 &&
                      (-x.p_N.z() - start_altitude_) < 0.05;
  const control::RateControlOutput out =
      rates_.update(gyro_B_, rate_sp_B_, 1.0 / config_.rate_loop_hz, telemetry_.landed);

  hsMixerInput in{};
  in.time = t;
  in.thrust = thrust;
  for (int k = 0; k < 3; ++k) in.torque[k] = out.tau_d_B[k];
  for (int i = 0; i < 2; ++i) {
    in.rotor_angle[i] = rotor_angle_[i].angle_at(t);
    in.rotor_speed[i] = rotor_angle_[i].speed_rad_s();
  }
  in.battery_voltage = sim.powertrain().battery_voltage(sim.data());
  mixer_.step(in, telemetry_.mixer);
  const hsMixerOutput& mo = telemetry_.mixer;
  for (int i = 0; i < 2; ++i) sim.set_throttle(i, mo.throttle[i]);
  for (int j = 0; j < std::min(2, sim.n_elevons()); ++j) sim.set_servo(j, mo.servo[j]);
  bool pos[3], neg[3];
  for (int k = 0; k < 3; ++k) {
    pos[k] = mo.torque_saturated_positive[k] != 0;
    neg[k] = mo.torque_saturated_negative[k] != 0;
  }
  rates_.set_saturation_status(pos, neg);
  telemetry_.thrust_cmd = thrust;
  telemetry_.tau_cmd_B = out.tau_d_B;
  telemetry_.sp_p_N = setpoint_.p_N;
}

void FlightSoftware::step(Simulation& sim) {
  const mjData* d = sim.data();
  const double t = d->time;
  read_truth(sim, t);
  for (int i = 0; i < 2; ++i) {
    EncoderReading r;
    if (encoders_[i].update(spin_sign_[i] * d->qpos[spin_qpos_[i]], t, r)) rotor_angle_[i].on_reading(r);
  }
  if (imu_timer_.due(t)) {
    const ImuSample s = imu_.sample(d->sensordata + gyro_adr_, d->sensordata + accel_adr_, t);
    // The EKF has converged on the turn-on gyro bias: subtract it (its walk remains).
    gyro_B_ = Eigen::Vector3d(s.w_B_rad_s) - gyro_bias_estimate_B_;
    accel_B_ = Eigen::Vector3d(s.a_B_m_s2);
    estimator_.on_gyro(gyro_B_);
  }
  if (position_timer_.due(t)) run_position(t);
  if (attitude_timer_.due(t)) run_attitude();
  if (rate_timer_.due(t)) run_rates_and_mixer(sim, t);
}

}  // namespace hongsim
