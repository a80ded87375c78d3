#include "stand/stand_rig.h"

#include <algorithm>
#include <cmath>

#include "fsw/cyclic_throttle.h"
#include "physics/powertrain.h"
#include "sensors/sensor_config.h"
#include "sim/model.h"

namespace hongsim {
namespace {
constexpr double kDeg = M_PI / 180;
}

StandRig::StandRig(ModelPtr model, StandOptions options)
    : options_(options),
      sim_(std::move(model), "stand"),
      rotor_(find_rotors(sim_.model()).at(0)),
      encoder_(encoder_params_from_model(sim_.model())),
      mixer_timer_(options.mixer_rate_hz) {
  const mjModel* m = sim_.model();
  force_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "load_cell_force")];
  torque_adr_ = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "load_cell_torque")];
  site_ = require_id(m, mjOBJ_SITE, "load_cell");
  sim_.set_wind(&wind_);
  // Tare: the load cell at rest carries the weight of the mount and the rotor. Read in static
  // equilibrium (mj_inverse at zero acceleration), not after a first step: a flap-compliant
  // blade (physics/blade_flap.h) starts to fall about its root at once, and a reading then
  // misses 0.17 N of the blades' weight (the rigid rotor reads the same either way).
  sim_.reset();
  mju_zero(sim_.data()->qacc, m->nv);
  mj_inverse(m, sim_.data());
  mju_copy3(tare_force_, sim_.data()->sensordata + force_adr_);
  mju_copy3(tare_torque_, sim_.data()->sensordata + torque_adr_);
}

double StandRig::rotor_angle() const {
  return rotor_.spin_sign * sim_.data()->qpos[rotor_.spin_qpos];
}

void StandRig::step(const StandPoint& p) {
  mjData* d = sim_.data();
  sim_.step1();
  EncoderReading reading;
  if (encoder_.update(rotor_angle(), d->time, reading)) estimator_.on_reading(reading);
  if (mixer_timer_.due(d->time)) {
    const double theta = options_.use_encoder ? estimator_.angle_at(d->time) : rotor_angle();
    const CyclicCommand cmd{p.throttle, p.amplitude, p.phase_deg * kDeg, p.gamma0_deg * kDeg};
    sim_.set_throttle(0, cyclic_throttle(cmd, theta, rotor_.spin_sign));
  }
  sim_.apply_effects();
  sim_.step2();
}

void StandRig::set_inflow(double v_axial, double v_inplane) {
  // The rotor frame does not turn with the spin (the mount is welded), so any state's frames
  // give the same direction.
  double R_WR[9], p_WR[3];
  rotor_frame_W(sim_.data(), rotor_, R_WR, p_WR);
  // Axial inflow comes from the thrust side: air moving along -n; in-plane along the hub's x.
  wind_.set({-v_axial * R_WR[2] + v_inplane * R_WR[0], -v_axial * R_WR[5] + v_inplane * R_WR[3],
             -v_axial * R_WR[8] + v_inplane * R_WR[6]});
  inflow_axial_ = v_axial;
  inflow_inplane_ = v_inplane;
}

void StandRig::warm_up(double throttle, double v_axial, double v_inplane) {
  const mjModel* m = sim_.model();
  sim_.reset();
  encoder_.reset();
  estimator_.reset();
  mixer_timer_.reset();
  mj_kinematics(m, sim_.data());  // frames of the reset state
  set_inflow(v_axial, v_inplane);
  const StandPoint steady{throttle, 0, 0, 0, v_axial, v_inplane};
  const int steps = static_cast<int>(std::lround(options_.spin_up_s / m->opt.timestep));
  for (int k = 0; k < steps; ++k) step(steady);
  DataPtr snapshot(mj_makeData(m));
  mj_copyData(snapshot.get(), m, sim_.data());
  warm_.emplace(WarmState{throttle, v_axial, v_inplane, std::move(snapshot), encoder_, estimator_, mixer_timer_});
}

void StandRig::begin(const StandPoint& p) {
  const mjModel* m = sim_.model();
  if (!warm_ || warm_->throttle != p.throttle || warm_->v_axial != p.v_axial_m_s ||
      warm_->v_inplane != p.v_inplane_m_s)
    warm_up(p.throttle, p.v_axial_m_s, p.v_inplane_m_s);
  else
    set_inflow(p.v_axial_m_s, p.v_inplane_m_s);  // an advance() since may have changed it
  mj_copyData(sim_.data(), m, warm_->data.get());
  encoder_ = warm_->encoder;
  estimator_ = warm_->estimator;
  mixer_timer_ = warm_->mixer_timer;
}

void StandRig::advance(const StandPoint& p) {
  if (p.v_axial_m_s != inflow_axial_ || p.v_inplane_m_s != inflow_inplane_) set_inflow(p.v_axial_m_s, p.v_inplane_m_s);
  step(p);
}

StandRig::LoadCellWrench StandRig::load_cell() const {
  const mjData* d = sim_.data();
  // As measure(): the sensor reads the stand's wrench on the rotor assembly, in the site frame.
  double f_site[3], t_site[3];
  for (int i = 0; i < 3; ++i) {
    f_site[i] = -(d->sensordata[force_adr_ + i] - tare_force_[i]);
    t_site[i] = -(d->sensordata[torque_adr_ + i] - tare_torque_[i]);
  }
  LoadCellWrench w;
  const double* R_WS = d->site_xmat + 9 * site_;
  mju_rotVecMat(w.force_W, f_site, R_WS);
  mju_rotVecMat(w.torque_W, t_site, R_WS);
  return w;
}

void StandRig::shift_rotor_angle(double delta_rad) {
  sim_.data()->qpos[rotor_.spin_qpos] += rotor_.spin_sign * delta_rad;
  encoder_.shift(delta_rad);
  estimator_.shift(delta_rad);
}

double StandRig::rotor_speed_rad_s() const { return rotor_.spin_sign * sim_.data()->qvel[rotor_.spin_dof]; }

StandMeasurement StandRig::measure(const StandPoint& p) {
  const mjModel* m = sim_.model();
  mjData* d = sim_.data();
  if (!warm_ || warm_->throttle != p.throttle || warm_->v_axial != p.v_axial_m_s ||
      warm_->v_inplane != p.v_inplane_m_s)
    warm_up(p.throttle, p.v_axial_m_s, p.v_inplane_m_s);
  else if (inflow_axial_ != p.v_axial_m_s || inflow_inplane_ != p.v_inplane_m_s)
    set_inflow(p.v_axial_m_s, p.v_inplane_m_s);  // an advance() since changed it
  mj_copyData(d, m, warm_->data.get());
  encoder_ = warm_->encoder;
  estimator_ = warm_->estimator;
  mixer_timer_ = warm_->mixer_timer;

  const int settle = static_cast<int>(std::lround(options_.settle_s / m->opt.timestep));
  for (int k = 0; k < settle; ++k) step(p);
  // Start on a revolution boundary, average over whole revolutions.
  const double rev = 2 * M_PI;
  const double settled_turns = std::floor(rotor_angle() / rev);
  while (std::floor(rotor_angle() / rev) == settled_turns) step(p);
  const double start_turns = std::floor(rotor_angle() / rev);

  const Powertrain& power = sim_.powertrain();
  const int hinge1 = rotor_.blades[0].hinge_qpos, hinge2 = rotor_.blades[1].hinge_qpos;
  const bool hinges = rotor_.has_blades;  // not in the quasi_steady rotor
  double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
  double speed = 0, motor_i = 0, battery_i = 0, peak = 0, hmin = hinges ? 1e9 : 0, hmax = hinges ? -1e9 : 0;
  long n = 0;
  while (std::floor(rotor_angle() / rev) - start_turns < options_.revolutions) {
    step(p);
    for (int i = 0; i < 3; ++i) {
      force[i] += d->sensordata[force_adr_ + i] - tare_force_[i];
      torque[i] += d->sensordata[torque_adr_ + i] - tare_torque_[i];
    }
    speed += d->qvel[rotor_.spin_dof];
    motor_i += power.motor_current(d, 0);
    battery_i += power.battery_current(d);
    if (hinges) {
      peak = std::max({peak, std::fabs(d->qpos[hinge1]), std::fabs(d->qpos[hinge2])});
      hmin = std::min(hmin, d->qpos[hinge1]);
      hmax = std::max(hmax, d->qpos[hinge1]);
    }
    ++n;
  }
  // Sensor frame -> world; the load cell reads what the stand exerts on the rotor
  // assembly, so the rotor's wrench on the stand is its negative.
  double f_site[3], t_site[3], f_W[3], t_W[3];
  for (int i = 0; i < 3; ++i) { f_site[i] = -force[i] / n; t_site[i] = -torque[i] / n; }
  const double* R_WS = d->site_xmat + 9 * site_;
  mju_rotVecMat(f_W, f_site, R_WS);
  mju_rotVecMat(t_W, t_site, R_WS);
  // Move the moment from the load-cell site to the hub: M_hub = M_site - r_site_hub x F.
  double R_WR[9], p_WR[3], r[3], rxf[3], t_hub_W[3], t_R[3], f_R[3];
  rotor_frame_W(d, rotor_, R_WR, p_WR);
  mju_sub3(r, p_WR, d->site_xpos + 3 * site_);
  mju_cross(rxf, r, f_W);
  mju_sub3(t_hub_W, t_W, rxf);
  mju_mulMatTVec(t_R, R_WR, t_hub_W, 3, 3);
  mju_mulMatTVec(f_R, R_WR, f_W, 3, 3);

  StandMeasurement out{};
  out.thrust_n = f_R[2];
  out.inplane_force_n = std::hypot(f_R[0], f_R[1]);
  out.moment_R_n_m[0] = t_R[0];
  out.moment_R_n_m[1] = t_R[1];
  out.moment_n_m = std::hypot(t_R[0], t_R[1]);
  // A thrust excess at azimuth psi gives the moment e_r(psi) x n: direction psi - 90 deg.
  out.thrust_azimuth_deg = std::atan2(t_R[0], -t_R[1]) / kDeg;
  out.shaft_torque_n_m = t_R[2];
  out.speed_rad_s = speed / n;
  out.motor_current_a = motor_i / n;
  out.battery_current_a = battery_i / n;
  out.hinge_peak_deg = peak / kDeg;
  out.hinge_swing_deg = 0.5 * (hmax - hmin) / kDeg;
  return out;
}

}  // namespace hongsim
