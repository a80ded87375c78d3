#include "physics/powertrain.h"

#include <cmath>

#include "sim/params.h"

namespace hongsim {

Powertrain::Powertrain(const mjModel* m, StateLayout& layout, int throttle_slot)
    : rotors_(find_rotors(m)),
      motor_on_(effect_enabled(m, "motor_esc")),
      battery_on_(effect_enabled(m, "battery")),
      throttle_slot_(throttle_slot),
      lag_(has_param(m, "esc_lag.tau_s") ? param(m, "esc_lag.tau_s") : 0.0, m->opt.timestep) {
  motor_.kv_rpm_per_v = param(m, "motor_esc.kv_rpm_per_v");
  motor_.resistance_ohm = param(m, "motor_esc.resistance_ohm");
  motor_.inductance_h = param(m, "motor_esc.inductance_h");
  motor_.no_load_current_a = param(m, "motor_esc.no_load_current_a");
  motor_.current_limit_a = param(m, "motor_esc.current_limit_a");
  motor_.latency_s = param(m, "motor_esc.latency_s");
  motor_.validate();
  battery_.cells = static_cast<int>(param(m, "battery.cells"));
  battery_.capacity_ah = param(m, "battery.capacity_ah");
  battery_.internal_resistance_ohm = param(m, "battery.internal_resistance_ohm");
  battery_.initial_soc = param(m, "battery.initial_soc");
  const auto soc = param_vector(m, "battery.ocv_soc");
  const auto volts = param_vector(m, "battery.ocv_cell_v");
  battery_.set_ocv_table(soc.data(), soc.size(), volts.data(), volts.size());
  battery_.validate();

  const double steps = motor_.latency_s / m->opt.timestep;
  delay_len_ = static_cast<int>(std::floor(steps)) + 2;
  delay_fraction_ = steps - std::floor(steps);
  rotor_slot_ = layout.reserve("motor_esc", static_cast<int>(rotors_.size()) * (3 + delay_len_));
  battery_slot_ = layout.reserve("battery", 3);  // soc, current, terminal voltage
  if (lag_.on()) lag_slot_ = layout.reserve("esc_lag", static_cast<int>(rotors_.size()));
}

void Powertrain::reset(const mjModel*, mjData* d) const {
  for (std::size_t i = 0; i < rotors_.size(); ++i)
    for (int k = 0; k < 3 + delay_len_; ++k) d->userdata[rotor_slot(static_cast<int>(i)) + k] = 0;
  if (lag_.on())
    for (std::size_t i = 0; i < rotors_.size(); ++i) d->userdata[lag_slot_ + i] = 0;  // ESC at rest
  const BatteryState b = battery_initial_state(battery_);
  d->userdata[battery_slot_] = b.soc;
  d->userdata[battery_slot_ + 1] = 0;
  d->userdata[battery_slot_ + 2] = battery_terminal_voltage(battery_, b, 0.0);
}

void Powertrain::step(const mjModel* m, mjData* d, const StepContext&) const {
  if (!motor_on_) return;
  BatteryState pack{d->userdata[battery_slot_], d->userdata[battery_slot_ + 1]};
  // The bus voltage uses the previous step's total current: one 0.1 ms step of lag on a
  // quantity whose own time constant (L/R ~ 0.3 ms) is longer.
  const double v_bus = battery_on_ ? battery_terminal_voltage(battery_, pack, pack.current_a)
                                   : battery_terminal_voltage(battery_, battery_initial_state(battery_), 0.0);
  double bus_current = 0;
  for (std::size_t i = 0; i < rotors_.size(); ++i) {
    double* slot = d->userdata + rotor_slot(static_cast<int>(i));
    double* line = slot + 3;  // line[0] newest command
    for (int k = delay_len_ - 1; k > 0; --k) line[k] = line[k - 1];
    line[0] = d->userdata[throttle_slot_ + i];
    // Averaged duty over this step: the first delay_fraction of it still sees the older
    // command (exact for a duty held between DShot frames).
    const int whole = delay_len_ - 2;
    double u = (1 - delay_fraction_) * line[whole] + delay_fraction_ * line[whole + 1];
    // The ESC's throttle filtering acts on the command as it arrives, after the latency.
    if (lag_.on()) u = lag_.step(d->userdata[lag_slot_ + i], u);
    MotorState state{slot[0]};
    const double omega = d->qvel[rotors_[i].spin_dof];
    const MotorEscOutput out = motor_esc_step(motor_, state, u, v_bus, omega, m->opt.timestep);
    slot[0] = state.current_a;
    slot[1] = out.shaft_torque_n_m;
    slot[2] = u;
    d->ctrl[rotors_[i].motor_actuator] = out.shaft_torque_n_m;
    bus_current += out.battery_current_a;
  }
  if (battery_on_) battery_step(battery_, pack, bus_current, m->opt.timestep);
  d->userdata[battery_slot_] = pack.soc;
  d->userdata[battery_slot_ + 1] = bus_current;
  d->userdata[battery_slot_ + 2] = v_bus;
}

}  // namespace hongsim
