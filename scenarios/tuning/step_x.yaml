# Tuning task (docs/tuning.md), not an experiment of the paper: in still air, hover, then a
# 1 m position step along world x (the pitch axis: body x at yaw 90 deg), and back. The
# position gains of both actuations are chosen on this task with the same rule, never on the
# paper's experiments.
experiment: tuning_step_x
control_mode: position
start: {on: air, position: [0, 0, 1.0], yaw_deg: 90}
duration: 16
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 2, position: [1, 0, 1.0], yaw_deg: 90}
    - {t: 9, position: [0, 0, 1.0], yaw_deg: 90}
metrics:
  # x error after each step: rms (how fast it gets there) and overshoot (x_err > 0 going
  # out, < 0 coming back: max and -min).
  - {id: x_err_rms_out_m, signal: x_err, stat: rms, from: 2, to: 9}
  - {id: x_err_rms_back_m, signal: x_err, stat: rms, from: 9, to: 16}
  - {id: overshoot_out_m, signal: x_err, stat: max, from: 2, to: 9}
  - {id: overshoot_back_m, signal: x_err, stat: min, from: 9, to: 16}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 2, to: 16}
