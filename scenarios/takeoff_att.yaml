# Paper IV-A, attitude-mode take-off: position controller off, desired attitude 0 (level
# hover attitude), the pilot ramps the throttle. Paper: max pitch error 8.6 deg (CEA, ground),
# 2.1 deg (CEA, lifted pedestal), 1.4 deg (SEA, ground).
experiment: takeoff_att
control_mode: attitude
start: {on: ground, position: [0, 0, 0], yaw_deg: 90}
duration: 4
trajectory:
  type: takeoff
  # normalised collective (MPC_THR_HOVER = 0.4 hovers): a ramp to 1.15 x hover thrust
  throttle_end: 0.46
  ramp_time: 2.5
  waypoints: [{t: 0, position: [0, 0, 0], yaw_deg: 90}]
metrics:
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 0, to: 4}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_abs, from: 0, to: 4}
  - {id: height_final_m, signal: pos_z, stat: final}
