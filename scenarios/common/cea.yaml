# Conventional elevon actuation: thrust and roll by the rotors, pitch and yaw both by the
# elevons (symmetric / differential deflection). Same controller structure as SEA, tuned
# separately (docs/tuning.md).
base: vehicle.yaml
actuation: cea
control:
  MC_PITCHRATE_P: 20.0
  # Position gains tuned on scenarios/tuning/step_x (1 m steps in still air) with the rule
  # both actuations share (docs/tuning.md): the smallest rms error with <= 10 cm overshoot
  # whose grid neighbours also keep it and stay within 1.5x.
  MPC_XY_P: 1.4
  MPC_XY_VEL_P_ACC: 4.0
