# Paper IV-D, SEA only: transition to fixed-wing flight, pitch -65 deg (wing 25 deg above the
# horizon), then keep accelerating. Paper: no pitch overshoot, 9.6 m/s reached, roll and yaw
# errors <= 5.3 / 3.8 deg.
base: common/sea.yaml
name: transition_sea
experiment: transition
control_mode: position
start: {on: air, position: [0, 0, 5.0], yaw_deg: 90}
duration: 16
# The paper's flight ended when the aircraft, still accelerating, reached 9.6 m/s; so does
# this one. (Flown on, it keeps accelerating and pitch does not hold: the wing's nose-down
# moment outgrows the cyclic's A_max 0.1 from ~9 m/s on, pitch falls to -82 deg by 14 m/s,
# docs/flight.md.)
stop_at_speed: 9.6
trajectory:
  type: transition
  start: 2.0
  pitch_deg: -65
  pitch_rate_deg_s: 30
  waypoints: [{t: 0, position: [0, 0, 5.0], yaw_deg: 90}]
metrics:
  - {id: pitch_min_deg, signal: pitch, stat: min, from: 2, to: 16}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 4.2, to: 16}
  - {id: speed_max_m_s, signal: speed, stat: max, from: 2, to: 16}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_abs, from: 2, to: 16}
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abs, from: 2, to: 16}
