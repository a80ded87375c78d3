#include "sim/simulation.h"

#include "physics/blade_element_rotor.h"
#include "physics/ground_pitch_disturbance.h"
#include "physics/powertrain.h"
#include "physics/rotor_geometry.h"
#include "physics/servo_effect.h"
#include "physics/wing_aero.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"

namespace hongsim {

Simulation::Simulation(ModelPtr model, std::string name)
    : model_(std::move(model)), name_(std::move(name)) {
  const mjModel* m = model_.get();
  n_rotors_ = static_cast<int>(find_rotors(m).size());
  throttle_slot_ = layout_.reserve("input.throttle", n_rotors_);
  if (n_rotors_ > 0) {
    auto powertrain = std::make_unique<Powertrain>(m, layout_, throttle_slot_);
    powertrain_ = powertrain.get();
    effects_.push_back(std::move(powertrain));
    auto aero = std::make_unique<BladeElementRotor>(m, layout_);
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
  if (has_effect_params(m, "ground_pitch_disturbance"))
    effects_.push_back(std::make_unique<GroundPitchDisturbance>(m, layout_, rotor_aero_));
  layout_.check_fits(m);
  data_.reset(mj_makeData(m));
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

void Simulation::apply_effects() {
  mjData* d = data_.get();
  mju_zero(d->xfrc_applied, 6 * model_->nbody);
  if (!effects_on_) return;
  for (const auto& e : effects_) e->step(model_.get(), d, ctx_);
}

void Simulation::step2() {
  mj_step2(model_.get(), data_.get());
  check_mujoco_warnings(data_.get(), name_, step_start_time_);
}

}  // namespace hongsim
