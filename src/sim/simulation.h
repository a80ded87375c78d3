#pragma once
// One simulated vehicle (or stand): the MuJoCo model and data plus the physics effects
// built from the model's parameters. A physics step is
//   mj_step1 (positions, velocities, pos/vel sensors) -> host hook (flight software,
//   sensors) -> effects add forces and advance their state -> mj_step2 (accelerations,
//   integration).
// Actuator inputs (ESC throttles, servo PWM commands) are written by the host into
// d->userdata slots, so mj_copyData captures the complete state.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/contact_gate.h"
#include "sim/effect.h"
#include "sim/environment.h"
#include "sim/model.h"
#include "sim/state_layout.h"
#include "sim/steady_wind.h"
#include "sim/wrench_fold.h"

namespace hongsim {

class RotorAero;
class Powertrain;
class ServoEffect;

class Simulation {
 public:
  explicit Simulation(ModelPtr model, std::string name = "simulation");
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const mjModel* model() const { return model_.get(); }
  mjModel* mutable_model() { return model_.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const std::string& name() const { return name_; }

  void reset();
  void step() { step1(); apply_effects(); step2(); }
  void step1();
  void apply_effects();
  void step2();  // throws MujocoWarning if MuJoCo warned (e.g. diverged)
  // apply_effects throws EffectFault when an effect leaves a non-finite body wrench,
  // generalized force or control, naming the effect, what it wrote and the time; a non-finite
  // command of the flight software is named as such. A non-finite state is left to MuJoCo's
  // own check in step2 (the effects only pass it on).

  // A fault injected into one effect, for reliability tests (issue 16 §4): from `from_s` of
  // simulated time on, the effect's step leaves a NaN in the first body's applied force.
  struct InjectedFault {
    std::string effect;
    double from_s = 0;
  };
  void inject_fault(InjectedFault fault) { fault_ = std::move(fault); }

  // Bare mj_step mode for the benchmark: all effects off, xfrc_applied left at zero.
  void set_effects_on(bool on) { effects_on_ = on; }
  // Contact gating (sim/contact_gate.h): step1 skips MuJoCo's collision detection when no
  // contact is geometrically possible. Exact (same trajectory bit for bit); on by default.
  void set_contact_gating(bool on) { gating_on_ = on; }
  bool collision_skipped() const { return collision_skipped_; }  // by the last step1
  // Acceleration-stage sensors (accelerometer, force, torque) cost a full RNE pass
  // (mj_rnePostConstraint). A host that samples them at a fixed rate (the IMU at 1 kHz)
  // sets that rate: mj_step2 then evaluates them only on the step before each tick, so the
  // sample the host reads at the tick is exactly the every-step value; between ticks they
  // hold the last one. 0 (default): every step, as the stand's load cell needs. (mj_forward
  // and mj_step, used outside the step loop, still evaluate them.)
  void set_acc_sensor_rate(double rate_hz);

  // The host's wind field (null: still air), plus the model's steady wind (wind.steady_m_s,
  // sim/steady_wind.h) if that is non-zero. wind() is what the aerodynamic effects query.
  void set_wind(const WindField* wind);
  const WindField& wind() const { return *ctx_.wind; }
  int n_rotors() const { return n_rotors_; }
  void set_throttle(int rotor, double u) { data_->userdata[throttle_slot_ + rotor] = u; }
  double throttle(int rotor) const { return data_->userdata[throttle_slot_ + rotor]; }
  int n_elevons() const { return n_elevons_; }
  // Elevon command: hinge angle in radians, taken by the servo at its next PWM frame.
  void set_servo(int elevon, double angle_rad) { data_->userdata[servo_slot_ + elevon] = angle_rad; }
  double servo_command(int elevon) const { return data_->userdata[servo_slot_ + elevon]; }

  // MuJoCo 2.2.2's Euler integrates joint damping implicitly, refactoring M + h B on every
  // step (~6 % of Hong He's step). MuJoCo 2.3.3+ can turn that off (mjDSBL_EULERDAMP) where
  // the damping is small against the timestep; 2.2.2 cannot, so step2 does it when every
  // damped dof has h b / M_ii <= kExplicitDampingLimit: the damping then acts through the
  // explicit passive force MuJoCo already puts in qfrc_passive. Off: always implicit.
  // The damping is the model's at construction (overlays are applied before).
  static constexpr double kExplicitDampingLimit = 0.2;
  void set_explicit_damping(bool on) { explicit_damping_ = on && damping_ratio_ <= kExplicitDampingLimit; }
  bool explicit_damping() const { return explicit_damping_; }
  double damping_ratio() const { return damping_ratio_; }  // max over dofs of h b / M_ii at qpos0

  const RotorAero& rotor_aero() const { return *rotor_aero_; }
  const Powertrain& powertrain() const { return *powertrain_; }
  const ServoEffect* servos() const { return servos_; }  // null on models without elevons
  const StateLayout& layout() const { return layout_; }

 private:
  ModelPtr model_;
  DataPtr data_;
  ContactGate gate_{model_.get()};
  std::string name_;
  StateLayout layout_;
  std::vector<std::unique_ptr<Effect>> effects_;
  const RotorAero* rotor_aero_ = nullptr;
  const Powertrain* powertrain_ = nullptr;
  const ServoEffect* servos_ = nullptr;
  UniformWind still_air_;
  SteadyWind steady_wind_{{0, 0, 0}, &still_air_};
  StepContext ctx_{&still_air_};
  int n_rotors_ = 0;
  int throttle_slot_ = 0;
  int n_elevons_ = 0;
  int servo_slot_ = 0;
  bool effects_on_ = true;
  double step_start_time_ = 0;  // named in divergence messages (MuJoCo resets d->time)
  bool gating_on_ = true;
  bool collision_skipped_ = false;
  double acc_sensor_rate_hz_ = 0;
  WrenchFold fold_{model_.get()};
  std::vector<double> saved_xfrc_, saved_qfrc_, saved_damping_;  // step2's scratch, sized once
  std::vector<double> pre_effects_qfrc_, pre_effects_ctrl_;      // apply_effects' scratch, sized once
  double damping_ratio_ = 0;
  bool explicit_damping_ = false;
  bool acc_sensors_due() const;
  void step_effect(const Effect& e, mjData* d) const;
  [[noreturn]] void throw_effect_fault();
  std::optional<InjectedFault> fault_;
};

}  // namespace hongsim
