#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "physics/blade_element_rotor.h"
#include "physics/blade_flap.h"
#include "physics/blade_hinge_friction.h"
#include "physics/blade_mass_imbalance.h"
#include "physics/body_aero.h"
#include "physics/com_offset.h"
#include "physics/ground_pitch_disturbance.h"
#include "physics/mass_error.h"
#include "physics/powertrain.h"
#include "physics/quasi_steady_rotor.h"
#include "physics/rotor_geometry.h"
#include "physics/servo_effect.h"
#include "physics/wing_aero.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"

namespace hongsim {

Simulation::Simulation(ModelPtr model, std::string name)
    : model_(std::move(model)), name_(std::move(name)) {
  // Changes to the compiled model (overlays have set their parameters): the airframe's
  // centre of mass, then the payload at the centre of mass that results, then rotor 1's blade
  // mass; one mj_setConst below covers all of them.
  bool mass_changed = apply_com_offset(model_.get());
  mass_changed = apply_mass_error(model_.get()) || mass_changed;
  mass_changed = apply_blade_mass_imbalance(model_.get()) || mass_changed;
  apply_blade_hinge_friction(model_.get());
  apply_blade_flap(model_.get());
  const mjModel* m = model_.get();
  if (has_param(m, "wind.steady_m_s")) {
    const std::vector<double> v = param_vector(m, "wind.steady_m_s");
    steady_wind_ = SteadyWind({v.at(0), v.at(1), v.at(2)}, &still_air_);
  }
  set_wind(nullptr);
  n_rotors_ = static_cast<int>(find_rotors(m).size());
  throttle_slot_ = layout_.reserve("input.throttle", n_rotors_);
  if (n_rotors_ > 0) {
    auto powertrain = std::make_unique<Powertrain>(m, layout_, throttle_slot_);
    powertrain_ = powertrain.get();
    effects_.push_back(std::move(powertrain));
    // The rotor model (DESIGN §10): blade_resolved unless the model is a generated
    // quasi_steady one (sim/quasi_steady_model.h), which carries its calibration.
    std::unique_ptr<RotorAero> aero;
    if (has_effect_params(m, "quasi_steady_rotor"))
      aero = std::make_unique<QuasiSteadyRotor>(m, layout_);
    else
      aero = std::make_unique<BladeElementRotor>(m, layout_);
    rotor_aero_ = aero.get();
    effects_.push_back(std::move(aero));
  }
  n_elevons_ = static_cast<int>(find_elevons(m).size());
  servo_slot_ = layout_.reserve("input.servo", n_elevons_);
  if (n_elevons_ > 0) {
    auto servos = std::make_unique<ServoEffect>(m, layout_, servo_slot_);
    servos_ = servos.get();
    effects_.push_back(std::move(servos));
  }
  // Airframe aerodynamics (after the rotors: they read this step's rotor inflow and thrust).
  if (has_effect_params(m, "wing_aero"))
    effects_.push_back(std::make_unique<WingAero>(m, layout_, rotor_aero_));
  if (has_effect_params(m, "body_aero"))
    effects_.push_back(std::make_unique<BodyAero>(m, layout_, rotor_aero_));
  if (has_effect_params(m, "ground_pitch_disturbance"))
    effects_.push_back(std::make_unique<GroundPitchDisturbance>(m, layout_, rotor_aero_));
  layout_.check_fits(m);
  data_.reset(mj_makeData(m));
  if (mass_changed) mj_setConst(model_.get(), data_.get());
  saved_xfrc_.assign(6 * m->nbody, 0.0);
  saved_qfrc_.assign(m->nv, 0.0);
  pre_effects_qfrc_.assign(m->nv, 0.0);
  pre_effects_ctrl_.assign(m->nu, 0.0);
  saved_damping_.assign(m->dof_damping, m->dof_damping + m->nv);
  for (int i = 0; i < m->nv; ++i)
    if (m->dof_damping[i] > 0)
      damping_ratio_ = std::max(damping_ratio_, m->opt.timestep * m->dof_damping[i] / m->dof_M0[i]);
  set_explicit_damping(true);
  reset();
}

Simulation::~Simulation() = default;

void Simulation::reset() {
  mj_resetData(model_.get(), data_.get());
  for (const auto& e : effects_) e->reset(model_.get(), data_.get());
  clear_mujoco_warnings(data_.get());
}

void Simulation::step1() {
  step_start_time_ = data_->time;
  mjModel* m = model_.get();
  collision_skipped_ = gating_on_ && gate_.contacts_impossible(m, data_.get());
  if (!collision_skipped_) {
    mj_step1(m, data_.get());
    return;
  }
  const int flags = m->opt.disableflags;
  m->opt.disableflags = flags | mjDSBL_CONTACT;  // for this mj_step1 only
  mj_step1(m, data_.get());
  m->opt.disableflags = flags;
}

namespace {

bool all_finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// Where in the applied inputs the first non-finite value is ("" if none).
std::string non_finite_input(const mjModel* m, const mjData* d) {
  auto named = [&](mjtObj type, int id) {
    const char* n = mj_id2name(m, type, id);
    return std::string(n ? n : "#" + std::to_string(id));
  };
  for (int i = 0; i < 6 * m->nbody; ++i)
    if (!std::isfinite(d->xfrc_applied[i])) return "a " + std::string(i % 6 < 3 ? "force" : "torque") + " on body '" + named(mjOBJ_BODY, i / 6) + "'";
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qfrc_applied[i])) return "a generalized force on dof " + std::to_string(i);
  for (int i = 0; i < m->nu; ++i)
    if (!std::isfinite(d->ctrl[i])) return "the control of actuator '" + named(mjOBJ_ACTUATOR, i) + "'";
  return "";
}

}  // namespace

void Simulation::step_effect(const Effect& e, mjData* d) const {
  e.step(model_.get(), d, ctx_);
  if (fault_ && e.name() == fault_->effect && d->time >= fault_->from_s && model_->nbody > 1)
    d->xfrc_applied[6] = std::numeric_limits<double>::quiet_NaN();
}

void Simulation::apply_effects() {
  mjData* d = data_.get();
  const mjModel* m = model_.get();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  if (!effects_on_) return;
  // What the effects start from, kept so a failure can run them again one by one.
  std::copy(d->qfrc_applied, d->qfrc_applied + m->nv, pre_effects_qfrc_.begin());
  std::copy(d->ctrl, d->ctrl + m->nu, pre_effects_ctrl_.begin());
  for (const auto& e : effects_) step_effect(*e, d);
  // One pass over what MuJoCo will read; only a failure pays for finding its source.
  if (!all_finite(d->xfrc_applied, 6 * m->nbody) || !all_finite(d->qfrc_applied, m->nv) || !all_finite(d->ctrl, m->nu))
    throw_effect_fault();
}

void Simulation::throw_effect_fault() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  // A non-finite state makes every effect's output non-finite: MuJoCo's QPOS/QVEL check in
  // step2 names it better than any effect could.
  if (!all_finite(d->qpos, m->nq) || !all_finite(d->qvel, m->nv)) return;
  std::ostringstream where;
  where << name_ << ": at t=" << d->time << " s ";
  for (int i = 0; i < n_rotors_; ++i)
    if (!std::isfinite(throttle(i)))
      throw EffectFault(where.str() + "the flight software's throttle command of rotor " + std::to_string(i + 1) + " is " +
                        std::to_string(throttle(i)));
  for (int i = 0; i < n_elevons_; ++i)
    if (!std::isfinite(servo_command(i)))
      throw EffectFault(where.str() + "the flight software's servo command of elevon " + std::to_string(i + 1) + " is " +
                        std::to_string(servo_command(i)));
  // Run the effects again one by one (this step is lost anyway) to find the first that wrote it.
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  std::copy(pre_effects_qfrc_.begin(), pre_effects_qfrc_.end(), d->qfrc_applied);
  std::copy(pre_effects_ctrl_.begin(), pre_effects_ctrl_.end(), d->ctrl);
  const std::string before = non_finite_input(m, d);
  if (before.empty()) {
    for (const auto& e : effects_) {
      step_effect(*e, d);
      const std::string what = non_finite_input(m, d);
      if (!what.empty())
        throw EffectFault(where.str() + "effect '" + std::string(e->name()) + "' wrote a non-finite value into " + what);
    }
  }
  throw EffectFault(where.str() + "a non-finite applied input" + (before.empty() ? std::string() : " (" + before + ")") +
                    " that no effect wrote: set outside the effects");
}

void Simulation::set_wind(const WindField* wind) {
  const WindField* base = wind ? wind : &still_air_;
  steady_wind_.set_base(base);
  ctx_.wind = steady_wind_.on() ? &steady_wind_ : base;
}

void Simulation::set_acc_sensor_rate(double rate_hz) {
  if (!(rate_hz >= 0 && std::isfinite(rate_hz)))
    throw std::invalid_argument(name_ + ": acc sensor rate must be a finite rate >= 0 Hz");
  acc_sensor_rate_hz_ = rate_hz;
}

bool Simulation::acc_sensors_due() const {
  if (acc_sensor_rate_hz_ <= 0) return true;
  // A RateTimer host fires on the first step at or after each tick and reads what the
  // previous step2 computed: evaluate when a tick lies in (t, t + dt]. Ticks in integer
  // nanoseconds as RateTimer computes them, so both agree on every tick. Stateless: the
  // answer depends on d->time only, which keeps the state in mjData.
  const double t = data_->time;
  const auto a_ns = static_cast<std::int64_t>(std::llround(t * 1e9));
  const auto b_ns = static_cast<std::int64_t>(std::llround((t + model_->opt.timestep) * 1e9));
  const auto k = static_cast<std::int64_t>(std::floor(b_ns * 1e-9 * acc_sensor_rate_hz_));
  for (std::int64_t j = k - 1; j <= k + 1; ++j) {
    const auto tick_ns = static_cast<std::int64_t>(std::llround(j * 1e9 / acc_sensor_rate_hz_));
    if (tick_ns > a_ns && tick_ns <= b_ns) return true;
  }
  return false;
}

void Simulation::step2() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  // mj_step2 of MuJoCo 2.2.2 (engine_forward.c) step by step, with three changes: the body
  // wrenches reach the generalized forces through WrenchFold instead of MuJoCo's per-body
  // mj_applyFT, the acceleration-stage sensors run only when due, and small joint damping
  // stays explicit (set_explicit_damping). For the dynamics xfrc_applied is folded into
  // qfrc_applied; both are restored before the sensors (the load cell's cfrc_ext includes
  // xfrc_applied) so hosts see them unchanged.
  const int nv = m->nv, nx = 6 * m->nbody;
  std::copy(d->xfrc_applied, d->xfrc_applied + nx, saved_xfrc_.begin());
  std::copy(d->qfrc_applied, d->qfrc_applied + nv, saved_qfrc_.begin());
  fold_.apply(m, d, saved_xfrc_.data(), d->qfrc_applied);
  mju_zero(d->xfrc_applied, nx);
  mj_fwdActuation(m, d);
  mj_fwdAcceleration(m, d);
  mj_fwdConstraint(m, d);
  std::copy(saved_xfrc_.begin(), saved_xfrc_.end(), d->xfrc_applied);
  std::copy(saved_qfrc_.begin(), saved_qfrc_.end(), d->qfrc_applied);
  if (acc_sensors_due()) mj_sensorAcc(m, d);
  mj_checkAcc(m, d);
  if (m->opt.enableflags & mjENBL_FWDINV) mj_compareFwdInv(m, d);
  if (explicit_damping_) {
    // mj_Euler without damping is MuJoCo's explicit branch; the damping force is in qfrc_passive.
    std::fill(m->dof_damping, m->dof_damping + nv, 0.0);
    mj_Euler(m, d);
    std::copy(saved_damping_.begin(), saved_damping_.end(), m->dof_damping);
  } else {
    mj_Euler(m, d);
  }
  check_mujoco_warnings(d, name_, step_start_time_);
}

}  // namespace hongsim
