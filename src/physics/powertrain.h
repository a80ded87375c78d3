#pragma once
// Effects "motor_esc" and "battery": the ESC applies each throttle command after its
// latency (and its throttle filtering, esc_lag.h), the averaged BLDC electrics give the shaft torque (written to the rotor's motor
// actuator ctrl), and the pack's terminal voltage sags with the total current and its
// state of charge. State (currents, command delay lines, state of charge) is in userdata.
#include <vector>

#include "physics/battery.h"
#include "physics/esc_lag.h"
#include "physics/motor_esc.h"
#include "physics/rotor_geometry.h"
#include "sim/effect.h"
#include "sim/state_layout.h"

namespace hongsim {

class Powertrain final : public Effect {
 public:
  // throttle_slot: userdata offset of the host's throttle commands, one per rotor.
  Powertrain(const mjModel* m, StateLayout& layout, int throttle_slot);

  std::string_view name() const override { return "motor_esc"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;

  const MotorEscParams& motor() const { return motor_; }
  const BatteryParams& battery() const { return battery_; }
  const EscLag& esc_lag() const { return lag_; }
  double motor_current(const mjData* d, int rotor) const { return d->userdata[rotor_slot(rotor)]; }
  double shaft_torque(const mjData* d, int rotor) const { return d->userdata[rotor_slot(rotor) + 1]; }
  double applied_throttle(const mjData* d, int rotor) const { return d->userdata[rotor_slot(rotor) + 2]; }
  double battery_voltage(const mjData* d) const { return d->userdata[battery_slot_ + 2]; }
  double battery_current(const mjData* d) const { return d->userdata[battery_slot_ + 1]; }
  double battery_soc(const mjData* d) const { return d->userdata[battery_slot_]; }

 private:
  // Per rotor: [current, torque, applied throttle, delay line...]
  int rotor_slot(int rotor) const { return rotor_slot_ + rotor * (3 + delay_len_); }

  std::vector<RotorRef> rotors_;
  MotorEscParams motor_;
  BatteryParams battery_;
  bool motor_on_, battery_on_;
  int throttle_slot_, rotor_slot_, battery_slot_;
  int delay_len_;          // commands kept: whole steps of latency + 1
  double delay_fraction_;  // fractional part of the latency in steps
  EscLag lag_;
  int lag_slot_ = -1;      // per rotor: the filter's output; reserved only when the lag is on
};

}  // namespace hongsim
