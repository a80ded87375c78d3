# Identification flight for the gap workflow: hover at 1 m with a 0.5 m step along
# world x, a 0.4 m climb and a 0.5 m step along world y, so thrust, roll, pitch and yaw all move
# and settle. Short enough for the gap workflow's many replays (14.5 s simulated with the
# pre-roll), long enough that every trim has settled for 2 s after each step.
base: ../hover.yaml
experiment: ident_hover
duration: 10
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 2, position: [0.5, 0, 1.0], yaw_deg: 90}
    - {t: 5, position: [0.5, 0, 1.4], yaw_deg: 90}
    - {t: 7.5, position: [0.5, 0.5, 1.4], yaw_deg: 90}
metrics:
  - {id: pos_err_median_m, signal: pos_err_norm, stat: median_abs, from: 0}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 0}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_abs, from: 0}
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abs, from: 0}
