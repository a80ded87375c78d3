# Paper IV-C(iii): the same fan; the vehicle steps 1 m sideways (body y, away from the fan)
# and back. Paper: yaw error max CEA 22.1 deg vs SEA 8.4 deg.
experiment: wind_step_y
control_mode: position
start: {on: air, position: [0, 0, 1.0], yaw_deg: 90}
duration: 24
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 8, position: [0, -1, 1.0], yaw_deg: 90}
    - {t: 16, position: [0, 0, 1.0], yaw_deg: 90}
fans:
  - {position: [-1.0, 0.3, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 0}
metrics:
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abs, from: 2, to: 24}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_abs, from: 2, to: 24}
  - {id: yaw_err_max_back_deg, signal: yaw_err, stat: max_abs, from: 16, to: 24}
