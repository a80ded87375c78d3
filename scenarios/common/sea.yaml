# Swashplateless-elevon actuation: thrust and roll by the rotors, pitch by the cyclic
# amplitude/phase of the motor throttle (eq. 1-3), yaw by the elevons. Mixer constants come
# from mjcf/mixer.xml (K_a, gamma0 from `hongsim stand`); gains tuned in docs/tuning.md.
base: vehicle.yaml
actuation: sea
control:
  MC_PITCHRATE_P: 20.0
