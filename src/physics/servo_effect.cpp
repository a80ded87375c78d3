#include "physics/servo_effect.h"

#include <cmath>
#include <string>

#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {

std::vector<ElevonRef> find_elevons(const mjModel* m) {
  std::vector<ElevonRef> out;
  for (int j = 1; optional_id(m, mjOBJ_BODY, "elevon" + std::to_string(j)) >= 0; ++j) {
    const std::string p = "elevon" + std::to_string(j);
    const int hinge = require_id(m, mjOBJ_JOINT, p + "_hinge");
    out.push_back({j, require_id(m, mjOBJ_ACTUATOR, p + "_servo"), m->jnt_qposadr[hinge], m->jnt_dofadr[hinge]});
  }
  return out;
}

ServoEffect::ServoEffect(const mjModel* m, StateLayout& layout, int command_slot)
    : elevons_(find_elevons(m)), on_(effect_enabled(m, "servo")), command_slot_(command_slot) {
  const double deg = M_PI / 180;
  params_.update_hz = param(m, "servo.update_hz");
  params_.rate_limit_rad_s = param(m, "servo.rate_limit_deg_s") * deg;
  params_.deadband_rad = param(m, "servo.deadband_deg") * deg;
  params_.max_rad = param(m, "servo.max_deflection_deg") * deg;
  params_.min_rad = -params_.max_rad;
  params_.validate();
  state_slot_ = layout.reserve("servo", 3 * static_cast<int>(elevons_.size()));
}

void ServoEffect::reset(const mjModel*, mjData* d) const {
  for (std::size_t j = 0; j < elevons_.size(); ++j) {
    const ServoState s = servo_initial_state(params_, d->qpos[elevons_[j].hinge_qpos]);
    double* slot = d->userdata + state_slot_ + 3 * j;
    slot[0] = s.latched_cmd_rad;
    slot[1] = s.position_rad;
    slot[2] = s.next_frame_time_s;
  }
}

void ServoEffect::step(const mjModel* m, mjData* d, const StepContext&) const {
  for (std::size_t j = 0; j < elevons_.size(); ++j) {
    double* slot = d->userdata + state_slot_ + 3 * j;
    const double cmd = d->userdata[command_slot_ + j];
    if (on_) {
      ServoState s{slot[0], slot[1], slot[2]};
      servo_step(params_, s, cmd, d->time, m->opt.timestep);
      slot[0] = s.latched_cmd_rad;
      slot[1] = s.position_rad;
      slot[2] = s.next_frame_time_s;
    } else {
      slot[1] = cmd;  // ideal servo: the hinge target follows the command at once
    }
    d->ctrl[elevons_[j].actuator] = slot[1];
  }
}

}  // namespace hongsim
