# A 1-hour SEA hover in the fans' gusts, blade-resolved (issue 16 §3): the long flight whose
# memory must stay flat and whose log must repeat bit for bit (tests/long_flight_test.cpp,
# label long). The paper's two fans (wind_hover.yaml) blow for 2 of every 5 minutes. Logged at
# 20 Hz: 72,000 rows.
base: [../common/sea.yaml, ../hover.yaml]
name: hover_gusts_1h
experiment: long_hover
duration: 3600
log_rate_hz: 20
fans:
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 60, off: 180}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 60, off: 180}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 360, off: 480}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 360, off: 480}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 660, off: 780}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 660, off: 780}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 960, off: 1080}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 960, off: 1080}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1260, off: 1380}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1260, off: 1380}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1560, off: 1680}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1560, off: 1680}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1860, off: 1980}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 1860, off: 1980}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2160, off: 2280}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2160, off: 2280}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2460, off: 2580}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2460, off: 2580}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2760, off: 2880}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 2760, off: 2880}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 3060, off: 3180}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 3060, off: 3180}
  - {position: [-1.0, 0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 3360, off: 3480}
  - {position: [-1.0, -0.25, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 3360, off: 3480}
metrics:
  - {id: pos_err_max_m, signal: pos_err_norm, stat: max_abs, from: 2}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 2}
