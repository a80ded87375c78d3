# Conventional elevon actuation: thrust and roll by the rotors, pitch and yaw both by the
# elevons (symmetric / differential deflection). Same controller structure as SEA, tuned
# separately (docs/tuning.md).
base: vehicle.yaml
actuation: cea
control:
  MC_PITCHRATE_P: 20.0
