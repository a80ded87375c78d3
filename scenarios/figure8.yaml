# Paper IV-B: 2 m x 1 m figure of eight, 4 cycles, period 5 s (first and last 7.5 s), yaw
# along the horizontal velocity. Paper (SEA vs CEA): position-norm error median 14.17 vs
# 15.35 cm, max 38.91 vs 40.64 cm; yaw error median 19.5 vs 27.1 deg, max 87.9 vs 119.3 deg.
experiment: figure8
control_mode: position
# Facing along the path's first tangent (heading 45 deg), so the yaw-along-velocity
# setpoint does not jump 45 deg when the trajectory starts.
start: {on: air, position: [0, 0, 1.2], yaw_deg: 45}
duration: 30
control:
  MPC_YAW_MODE: 3
  # "the yaw angle is commanded to maintain the body x-axis same as the horizontal component
  # of the velocity direction": the vehicle's velocity, as estimated (docs/flight.md, figure
  # of eight: the trajectory's velocity gives 4x smaller maxima than the paper's 88/119 deg).
  HS_YAW_VEL_SRC: 1
trajectory:
  type: figure8
  center: [0, 0, 1.2]
  length: 2.0
  width: 1.0
  cycles: 4
  period: 5.0
  ramp_period: 7.5
  start: 2.0
  yaw_along_velocity: true
metrics:
  - {id: pos_err_median_cm, signal: pos_err_norm, stat: median_abs, from: 2, to: 27, scale: 100}
  - {id: pos_err_max_cm, signal: pos_err_norm, stat: max_abs, from: 2, to: 27, scale: 100}
  - {id: yaw_err_median_deg, signal: yaw_err, stat: median_abs, from: 2, to: 27}
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abs, from: 2, to: 27}
