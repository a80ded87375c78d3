# Paper IV-C(ii): one fan blowing on one side of the main wing. The vehicle hovers 1 m from
# it, steps 1 m downwind (body x) and back. Paper: CEA oscillates in pitch, yaw error up to
# 31.2 deg, roll up to 8.2 deg; SEA shows no oscillation.
experiment: wind_step_x
control_mode: position
start: {on: air, position: [0, 0, 1.0], yaw_deg: 90}
duration: 24
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 8, position: [1, 0, 1.0], yaw_deg: 90}
    - {t: 16, position: [0, 0, 1.0], yaw_deg: 90}
fans:
  - {position: [-1.0, 0.3, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 0}
metrics:
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abs, from: 2, to: 24}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_abs, from: 2, to: 24}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 2, to: 24}
  - {id: yaw_err_max_back_deg, signal: yaw_err, stat: max_abs, from: 16, to: 24}
