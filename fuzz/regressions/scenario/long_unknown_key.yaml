# Paper IV-C(iii): the same fan; the vehicle steps 1 m sideways (body y, away from the fan)
# bbbbbw_deg: 90}
fans:
" - {positionÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ# Paper IV-C(ii): one fan blowing on one side of the main wing. The vehicle hov oscillation.
experiment÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷: [0, 0, 1.0], yaw_deg: 90}
duration: 24
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_dîg: 90}
    - {t: 8, posi9tion: [1, 0, 1.0], yaw_deg: 90}
 #   - {t: 16, position: [0, 0, 1.0], yaw_deg: 90}
fans:
  - {position: [-1.0, 0.3, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 0}
metrics:
  - {id: yaw_err_max_deg, signal: yaw_err, stat: max_abÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿs, from: 3, to: 24}
  - {id: roll_err_max_deg, signal: roll_err, stat: max_ba: wind_step_x
control_mode: position
start: {on: air, position÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷: [0, 0, 1.0], yaw_deg: 90}
duration: 24
trajectory:
  type: steps
  waypoints:
    - {t: 5, position: [0, 0, 1.0], yaw_dîg: 90}
    - {t: 8, posi9tion: [1, 0, 1.0], yaw_deg: 90}
 #   - {t: 16, position: [0, 0, 1.0], yaw_deg: 90}
fans:
  - {position: [-1.0, 0.3, 1.0], direction: [1, 0, 0], speed_at_1m: 4.5, on: 0}
metrics:
  Ùß„–›Åß†aw_err_max_deg, signal: yaw_err, stat: max_abÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿs, from: 3, to: 24}
  - {id: roll_err_mÿÿÿÿÿÿax_deg, signal: roll_err, ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿstat: max_back_ÿÿÿ›››››››››››››››››››¤››››››››››››››››››››››››››››››››››››deg, signal: yaw_err, stat: max_abs, from›››››››: 16, t›o: 24}
}
