# The paper's experiments (DESIGN 6) and the numbers it reports: `hongsim paper` runs every
# scenario listed here and compares. `better` says which way the comparison of the paper
# goes: "sea_lower" = SEA's value is lower than CEA's (the paper's claim), etc.
comparisons:
  - {id: takeoff_att.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_ground.yaml, paper_sea: 1.4, paper_cea: 8.6, better: sea_lower, cea_over_sea_min: 2.5}
  - {id: takeoff_att.pitch_err_max_deg_cea_pedestal, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_pedestal.yaml, paper_sea: 1.4, paper_cea: 2.1, better: sea_lower,
     why: "SEA takes off from the floor, where the ground pitch disturbance (1 % T D) acts at lift-off, and
       CEA here from the pedestal, where it has decayed (h/D ~ 0.9) and only the 2 mm centre-of-mass offset
       remains. Both maxima fall at lift-off (SEA t = 2.38 s, CEA 2.48 s, thrust 25 N, K_a at its hover value):
       SEA rejects the larger disturbance to 0.59 deg against CEA-on-the-ground's 1.63, but not below the
       undisturbed pedestal case's 0.39. The paper's SEA (1.4) beat its pedestal CEA (2.1); the disturbance
       magnitudes here are estimates. The ratios the issue asks for hold: CEA ground 4.2x pedestal, 2.8x SEA."}
  - {id: takeoff_pos.x_err_max_m, metric: x_err_max_m, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: 0.04, paper_cea: 0.79, better: sea_lower, sea_over_cea_max: 0.15,
     why: "SEA's error is 14 % of CEA's (0.8 vs 6.0 cm; paper 5 %), both an order of magnitude smaller than the
       paper's: the near-ground pitch disturbance (centre-of-mass offset 2 mm + ground_pitch_disturbance
       1 % T D) is an estimate, and the take-off ramp lifts the vehicle out of ground effect (h/D > 0.3)
       within ~0.3 s."}
  - {id: takeoff_pos.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: null, paper_cea: 14.7, better: sea_lower}
  - {id: figure8.pos_err_median_cm, metric: pos_err_median_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 14.17, paper_cea: 15.35, better: sea_lower}
  - {id: figure8.pos_err_max_cm, metric: pos_err_max_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 38.91, paper_cea: 40.64, better: sea_lower}
  - {id: figure8.yaw_err_median_deg, metric: yaw_err_median_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 19.5, paper_cea: 27.1, better: sea_lower,
     why: "Neither actuation saturates an elevon in the simulated figure of eight (0.0 % of the time for both),
       so yaw has the same loop and the same authority in SEA and CEA and their errors are equal within 0.3 deg.
       The paper's explanation, CEA's elevons saturating under the shared pitch demand, needs pitch demands near
       the elevons' 0.67 N m; ours stay well below it."}
  - {id: figure8.yaw_err_max_deg, metric: yaw_err_max_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 87.9, paper_cea: 119.3, better: sea_lower}
  - {id: wind_hover.x_err_median_cm, metric: x_err_median_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.77, paper_cea: 3.83, better: sea_lower,
     why: "The modelled fans push the wing with 4.5 N (0.52 N m nose moment) at 4.5 m/s. CEA holds pitch with
       both elevons at ~18 deg, whose lift (normal to the wing, along body x) cancels much of the push: it
       tilts 3.5 deg. SEA holds pitch with the cyclic, which makes no body-x force, and must tilt 12 deg,
       so the push displaces it further before its position loop (integral MPC_XY_VEL_I_ACC 0.6) takes it
       back. The paper's errors (< 8 cm) imply a far smaller push on the real aircraft."}
  - {id: wind_hover.x_err_max_cm, metric: x_err_max_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 6.60, paper_cea: 7.92, better: sea_lower,
     why: "As for the median: CEA's deflected elevons counter the fan's push directly, SEA must tilt."}
  - {id: wind_hover.pitch_err_median_deg, metric: pitch_err_median_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.32, paper_cea: 1.09, better: sea_higher,
     why: "The fans' 0.52 N m takes ~78 % of the elevons' 0.67 N m, so CEA tracks pitch with little margin
       (median error 1.4 deg) while the cyclic (1.0 N m) has plenty (0.6 deg); in the paper the two were close
       (1.1 vs 1.3 deg), consistent with a smaller fan load there."}
  - {id: wind_hover.pitch_err_max_deg, metric: pitch_err_max_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 4.08, paper_cea: 5.78, better: sea_lower}
  - {id: wind_step_x.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 31.2, better: sea_lower}
  - {id: wind_step_x.roll_err_max_deg, metric: roll_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 8.2, better: sea_lower}
  - {id: wind_step_y.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_y_sea.yaml, cea: wind_step_y_cea.yaml,
     paper_sea: 8.4, paper_cea: 22.1, better: sea_lower}
  - {id: transition.pitch_min_deg, metric: pitch_min_deg, sea: transition_sea.yaml, paper_sea: -65.0,
     sea_min: -67.0, sea_max: -63.0,
     why: "The airframe's aerodynamic pitch moment at -65 deg and 9.6 m/s is 1.15 N m nose-down (held aircraft,
       C = 0.6; 0.84 N m without propwash), more than the cyclic's 2 K_a A_max = 1.0 N m, so SEA cannot trim
       the attitude the paper flew and pitch runs on to -90 deg. The moment comes from the wing's lift acting
       ~10 cm behind the centre of mass, whose position relative to the wing is an estimate from photos
       (docs/airframe.md). As the pitch runs away the altitude loop (vertical-velocity PI around the hover
       thrust) saturates the motors, and the vehicle overspeeds. A slower pitch ramp does not help, it
       fails earlier: at 10 deg/s pitch runs away at -44 deg and 7 m/s, at 5 deg/s at -33 deg and 6 m/s
       (0.94 N m demanded), because at small pitch the stalled wing meets the flow nearly broadside with
       its normal force near mid-chord, ~11 cm behind the centre of mass. Allowing the cyclic more
       amplitude (mixer.A_max 0.2 or 0.3, past the stand's linear range) does not save it either."}
  - {id: transition.speed_max_m_s, metric: speed_max_m_s, sea: transition_sea.yaml, paper_sea: 9.6, sea_min: 9.0,
     why: "Reached, but past the paper's 9.6 m/s: see transition.pitch_min_deg."}
  - {id: transition.roll_err_max_deg, metric: roll_err_max_deg, sea: transition_sea.yaml, paper_sea: 5.3}
  - {id: transition.yaw_err_max_deg, metric: yaw_err_max_deg, sea: transition_sea.yaml, paper_sea: 3.8}
