#pragma once
// A physical effect: computes its force/torque contribution from the current state and
// adds it through mjData (xfrc_applied or actuator ctrl), advancing its own state (kept in
// d->userdata) by one physics step. Effects are const objects built from the model:
// like mjModel they hold configuration only.
#include <mujoco/mujoco.h>

#include <string_view>

#include "sim/environment.h"

namespace hongsim {

struct StepContext {
  const WindField* wind;
};

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  // Initialise this effect's state in d->userdata (called after mj_resetData).
  virtual void reset(const mjModel* m, mjData* d) const {}
  // Called between mj_step1 and mj_step2: positions, velocities and sensors of the
  // current step are up to date.
  virtual void step(const mjModel* m, mjData* d, const StepContext& ctx) const = 0;
};

}  // namespace hongsim
