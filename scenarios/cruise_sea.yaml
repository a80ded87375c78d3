# Table I's cruise point as a check of the airframe model: level flight at the paper's cruise
# speed of 9 m/s (Table I: 9 A cruise current, 12 A in hover). Not one of the paper's
# experiments: it measures what the estimated wing (docs/airframe.md) costs in current at the
# speed the paper's aircraft cruises at. Flown in position mode, so the controller finds the
# attitude that balances weight, wing force and thrust at 9 m/s (the paper gives no cruise
# attitude); SEA, as the paper's fixed-wing flight.
base: common/sea.yaml
name: cruise_sea
experiment: cruise
control_mode: position
start: {on: air, position: [0, 0, 5.0], yaw_deg: 90}
duration: 18
control:
  # Let the position loop reach the trim: 9 m/s takes more than the hover-tuned limits
  # (5 m/s, 45 deg of tilt, 5 m/s2 of horizontal acceleration demand).
  MPC_XY_VEL_MAX: 12
  MPC_TILTMAX_AIR: 80
  MPC_ACC_HOR_MAX: 20
trajectory:
  type: cruise
  start: 2.0
  speed: 9.0
  accel_time: 5.0
metrics:
  - {id: hover_battery_a_mean, signal: battery_a, stat: mean, from: 0.5, to: 2}
  - {id: battery_a_mean, signal: battery_a, stat: mean, from: 10, to: 18}
  - {id: pitch_mean_deg, signal: pitch, stat: mean, from: 10, to: 18}
  - {id: speed_mean_m_s, signal: speed, stat: mean, from: 10, to: 18}
  - {id: z_err_max_m, signal: z_err, stat: max_abs, from: 10, to: 18}
  - {id: pos_err_median_cm, signal: pos_err_norm, stat: median_abs, from: 10, to: 18, scale: 100}
