#pragma once
// Effect "servo": the KST elevon servos. The host writes a command per elevon (radians of
// hinge angle) into d->userdata; each servo latches it at its 50 Hz PWM frame, slews at
// its rate limit with a deadband, and its internal target drives the MuJoCo position
// actuator elevon{j}_servo. Servo state (latched command, target, next frame) is in userdata.
#include <vector>

#include "physics/servo.h"
#include "sim/effect.h"
#include "sim/state_layout.h"

namespace hongsim {

struct ElevonRef {
  int index;  // 1-based
  int actuator, hinge_qpos, hinge_dof;
};
std::vector<ElevonRef> find_elevons(const mjModel* m);

class ServoEffect final : public Effect {
 public:
  ServoEffect(const mjModel* m, StateLayout& layout, int command_slot);
  std::string_view name() const override { return "servo"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;
  const ServoParams& params() const { return params_; }
  double target(const mjData* d, int elevon) const { return d->userdata[state_slot_ + 3 * elevon + 1]; }

 private:
  std::vector<ElevonRef> elevons_;
  ServoParams params_;
  bool on_;
  int command_slot_, state_slot_;
};

}  // namespace hongsim
