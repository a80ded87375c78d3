base: base.yaml
name: derived
actuation: sea
rotor_model: quasi_steady

---8<---
# Hover at 1 m in still air (the closed-loop regression check: holds +-2 cm).
experiment: hover
start: {on: air, position: [0, 0, 1.0], yaw_deg: 90}
duration: 10
trajectory:
  type: hold
  waypoints: [{t: 0, position: [0, 0, 1.0], yaw_deg: 90}]
metrics:
  - {id: pos_err_max_m, signal: pos_err_norm, stat: max_abs, from: 2}
  - {id: pos_err_median_m, signal: pos_err_norm, stat: median_abs, from: 2}
  - {id: pitch_err_max_deg, signal: pitch_err, stat: max_abs, from: 2}
