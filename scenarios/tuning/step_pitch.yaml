# Tuning task (docs/tuning.md), not an experiment of the paper: hover in still air, then a
# 10 deg pitch step (nose towards +x) held for 2 s with the altitude held by the transition
# thrust law, the pitch loop's (rate and attitude gains') step response. The pitch gains of
# both actuations are chosen on this task with the same rule as the position gains.
experiment: tuning_step_pitch
control_mode: position
start: {on: air, position: [0, 0, 3.0], yaw_deg: 90}
duration: 3.0
trajectory:
  type: transition
  start: 1.0
  pitch_deg: -10
  pitch_rate_deg_s: 1000
  waypoints: [{t: 0, position: [0, 0, 3.0], yaw_deg: 90}]
metrics:
  - {id: pitch_err_rms_deg, signal: pitch_err, stat: rms, from: 1.0, to: 3.0}
  - {id: pitch_min_deg, signal: pitch, stat: min, from: 1.0, to: 3.0}
