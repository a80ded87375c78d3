# Swashplateless-elevon actuation: thrust and roll by the rotors, pitch by the cyclic
# amplitude/phase of the motor throttle (eq. 1-3), yaw by the elevons. Mixer constants come
# from mjcf/mixer.xml (K_a, gamma0 from `hongsim stand`); gains tuned in docs/tuning.md.
base: vehicle.yaml
actuation: sea
control:
  MC_PITCHRATE_P: 20.0
  # Position gains tuned on scenarios/tuning/step_x (1 m steps in still air) with the rule
  # both actuations share (docs/tuning.md): the smallest rms error with <= 10 cm overshoot
  # whose grid neighbours also keep it and stay within 1.5x.
  MPC_XY_P: 2.2
  MPC_XY_VEL_P_ACC: 5.0
