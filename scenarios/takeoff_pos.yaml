# Paper IV-A, position-mode take-off with a gradual throttle: the position controller
# decides the throttle, which rises slowly (take-off thrust ramp), so the vehicle lingers
# in ground effect. Paper: CEA x error 0.79 m with 14.7 deg pitch error; SEA 0.04 m (5.1 %).
experiment: takeoff_pos
control_mode: position
start: {on: ground, position: [0, 0, 0], yaw_deg: 90}
duration: 10
trajectory:
  type: takeoff
  height: 1.0
  climb_time: 6.0
  ramp_time: 5.0
  waypoints: [{t: 0, position: [0, 0, 0], yaw_deg: 90}]
metrics:
  - {id: x_err_max_m, signal: x_err, stat: max_abs, from: 0, to: 10}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 0, to: 10}
  - {id: pos_err_max_m, signal: pos_err_norm, stat: max_abs, from: 0, to: 10}
