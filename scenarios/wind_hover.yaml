# Paper IV-C(i): two fans side by side, 1 m from the hover point, ~4.5 m/s on body x;
# off, on once the vehicle hovers, then off again. Paper (SEA vs CEA): x error median 1.77
# vs 3.83 cm, max 6.60 vs 7.92 cm; pitch error median 1.32 vs 1.09 deg, max 4.08 vs 5.78 deg.
experiment: wind_hover
control_mode: position
start: {on: air, position: [0, 0, 1.0], yaw_deg: 90}
duration: 20
trajectory:
  type: hold
  waypoints: [{t: 0, position: [0, 0, 1.0], yaw_deg: 90}]
fans:
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 4, off: 14}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 4, off: 14}
metrics:
  - {id: x_err_median_cm, signal: x_err, stat: median_abs, from: 4, to: 20, scale: 100}
  - {id: x_err_max_cm, signal: x_err, stat: max_abs, from: 4, to: 20, scale: 100}
  - {id: pitch_err_median_deg, signal: pitch_err, stat: median_abs, from: 4, to: 20}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 4, to: 20}
