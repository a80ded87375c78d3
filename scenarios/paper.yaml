# The paper's experiments (DESIGN 6) and the numbers it reports: `hongsim paper` runs every
# scenario listed here and compares. `better` says which way the comparison of the paper
# goes: "sea_lower" = SEA's value is lower than CEA's (the paper's claim), etc. Issue 3's required
# outcomes: cea_over_sea_min / sea_over_cea_max (ratios), sea_min / sea_max (SEA-only bounds),
# required_direction (the paper's direction itself), reference + reference_over_cea_min (a third
# run against this comparison's CEA run).
comparisons:
  - {id: takeoff_att.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_ground.yaml, paper_sea: 1.4, paper_cea: 8.6, better: sea_lower, cea_over_sea_min: 2.5}
  - {id: takeoff_att.pitch_err_max_deg_cea_pedestal, metric: pitch_err_max_deg, sea: takeoff_att_sea_ground.yaml,
     cea: takeoff_att_cea_pedestal.yaml, paper_sea: 1.4, paper_cea: 2.1, better: sea_lower,
     reference: takeoff_att_cea_ground.yaml, reference_over_cea_min: 2.5,
     why: "SEA takes off from the floor, where the ground pitch disturbance (1 % T D) acts at lift-off, and
       CEA here from the pedestal, where it has decayed (h/D ~ 0.9) and only the 2 mm centre-of-mass offset
       remains. Both maxima fall at lift-off: SEA rejects the larger disturbance to 0.61 deg (CEA on the
       ground: 8.73), but not below the undisturbed pedestal case's 0.36; without the ground pitch
       disturbance they are 0.27 and 0.32, the centre-of-mass offset alone. The paper's pedestal CEA has 2.1
       deg, 6x ours: whatever else disturbed it there is not modelled. The ratios the issue asks for hold:
       CEA ground 24x pedestal, 14x SEA (docs/flight.md, take-off)."}
  - {id: takeoff_pos.x_err_max_m, metric: x_err_max_m, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: 0.04, paper_cea: 0.79, better: sea_lower, sea_over_cea_max: 0.15}
  - {id: takeoff_pos.pitch_err_max_deg, metric: pitch_err_max_deg, sea: takeoff_pos_sea.yaml, cea: takeoff_pos_cea.yaml,
     paper_sea: null, paper_cea: 14.7, better: sea_lower}
  - {id: figure8.pos_err_median_cm, metric: pos_err_median_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 14.17, paper_cea: 15.35, better: sea_lower}
  - {id: figure8.pos_err_max_cm, metric: pos_err_max_cm, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 38.91, paper_cea: 40.64, better: sea_lower}
  - {id: figure8.yaw_err_median_deg, metric: yaw_err_median_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 19.5, paper_cea: 27.1, better: sea_lower, required_direction: true,
     why: "Depends on whose velocity the heading follows (docs/flight.md, figure of eight). With the vehicle's
       own (HS_YAW_VEL_SRC 1, bundled) the setpoint carries CEA's larger tracking errors and CEA's elevons,
       also carrying pitch, sit on their stop 9 % of the time (SEA's never): SEA 9.1 vs CEA 16.0 deg. With
       the trajectory's smooth heading neither saturates and both are equal (5.5 vs 5.0 deg)."}
  - {id: figure8.yaw_err_max_deg, metric: yaw_err_max_deg, sea: figure8_sea.yaml, cea: figure8_cea.yaml,
     paper_sea: 87.9, paper_cea: 119.3, better: sea_lower, required_direction: true,
     why: "As for the median: SEA 64.3 vs CEA 98.9 deg with the vehicle's own heading (the paper's scale),
       23.6 vs 23.4 with the trajectory's, where no elevon saturates."}
  - {id: wind_hover.x_err_median_cm, metric: x_err_median_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.77, paper_cea: 3.83, better: sea_lower}
  - {id: wind_hover.x_err_max_cm, metric: x_err_max_cm, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 6.60, paper_cea: 7.92, better: sea_lower}
  - {id: wind_hover.pitch_err_median_deg, metric: pitch_err_median_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 1.32, paper_cea: 1.09, better: sea_higher,
     why: "Both small and close (SEA 0.47, CEA 0.54 deg), neither saturates an elevon (0.0 % of the time):
       with the elevons carrying only the flap's share of the cross-flow load (session 3) the fans' nose
       moment stays well inside both the elevons' and the cyclic's authority. The errors are the attitude loop
       trailing a setpoint that the position loop moves with the estimator's 2 cm/s velocity noise; the paper's
       SEA 1.3 vs CEA 1.1 deg has no counterpart here."}
  - {id: wind_hover.pitch_err_max_deg, metric: pitch_err_max_deg, sea: wind_hover_sea.yaml, cea: wind_hover_cea.yaml,
     paper_sea: 4.08, paper_cea: 5.78, better: sea_lower}
  - {id: wind_step_x.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 31.2, better: sea_lower, required_direction: true}
  - {id: wind_step_x.roll_err_max_deg, metric: roll_err_max_deg, sea: wind_step_x_sea.yaml, cea: wind_step_x_cea.yaml,
     paper_sea: null, paper_cea: 8.2, better: sea_lower}
  - {id: wind_step_y.yaw_err_max_deg, metric: yaw_err_max_deg, sea: wind_step_y_sea.yaml, cea: wind_step_y_cea.yaml,
     paper_sea: 8.4, paper_cea: 22.1, better: sea_lower, required_direction: true}
  - {id: transition.pitch_min_deg, metric: pitch_min_deg, sea: transition_sea.yaml, paper_sea: -65.0,
     sea_min: -67.0, sea_max: -63.0,
     why: "Pitch reaches -65 deg at 8.8 m/s and runs on at the ramp's 30 deg/s, 2.4 deg past the target by the
       paper's final 9.6 m/s, where the flight ends (stop_at_speed). The airframe's nose-down moment at -65
       deg grows with the dynamic pressure (0.63 N m at 7 m/s, 0.83 N m at 9.6 m/s, held aircraft,
       docs/flight.md), and the cyclic cannot grow with it: holding altitude at -65 deg takes the collective
       to C = 0.9 (31 N from both rotors in the 9 m/s inflow, 36 A from the battery), so the amplitude is
       pinned at 0.1 by the throttle headroom (A <= 1 - C) as well as by A_max. With A_max 0.15 the mixer
       gets A = 0.11 and the overshoot is the same (2.3 deg). It is the start of a divergence, not an
       overshoot: flown on (stop_at_speed 30) pitch falls to -82.6 deg by 14 m/s with the cyclic on A_max
       0.1; with A_max 0.15 and a pitch-rate integrator limit that carries the ~1 N m trim moment
       (MC_PR_INT_LIM 25) it comes back to -65.6 deg by 15.6 m/s (A = 0.124), but the first 70 ms, and so
       pitch_min, stay the same (docs/flight.md). The in-plane flow costs little: hongsim
       stand's incidence study (C = 0.71, 9.6 m/s at 25 deg to the shaft) gives K_a 5.52 N m against 5.59
       with the axial part alone. The gap behind it: the wing, post-stall at 25 deg, carries only ~9 N of the
       22 N weight at 9.6 m/s, so holding altitude takes 31 N of thrust, which also accelerates the aircraft
       at ~10 m/s2 (0 to 9.6 m/s in 2.3 s); the paper cruises at 9 m/s on 9 A (Table I, attitude not given),
       a quarter of the 36 A drawn here (level flight at -65 deg would need C_L 1.3-1.6 on 0.308 m2). The wing's chord and
       its position relative to the centre of mass are estimates from photos (docs/airframe.md). A
       Viterna post-stall plateau (more lift, also more nose-down moment) makes it worse: 6 deg
       (docs/aerodynamics.md). The 2 deg limit lies inside the estimates' uncertainty
       (scripts/sensitivity.py, pitch_min): wing stall 12 / 14 / 16 / 18 deg -66.5 / -67.3 / -68.3 / -69.2;
       plate normal force cd90 1.0 / 1.2 / 1.5 -66.4 / -67.3 / -68.3; slipstream jet_lift_factor 0.3 / 0.5 /
       0.7 -64.6 (9.6 m/s reached before -65 deg) / -67.3 / -70.1. The bundled values were set before the
       transition was flown and are kept. The pod and gear aerodynamics (body_aero, session 6) add +0.04 N m
       nose-up at 9.6 m/s but also 0.4 N of drag: 9.6 m/s comes 20 ms later, 2.36 instead of 2.34 deg.
       Held out in hongsim gap --metrics measured/table1_cruise.yaml (docs/validation.md): unexplained with the
       cruise current; the measured drive-chain delay of PULSAR's rotor (4.8 ms, case A there) with the paper's
       constant gamma0 would take it to -73.2 deg."}
  - {id: transition.speed_max_m_s, metric: speed_max_m_s, sea: transition_sea.yaml, paper_sea: 9.6, sea_min: 9.0,
     why: "The flight ends at the paper's final speed (stop_at_speed 9.6): reached."}
  - {id: transition.roll_err_max_deg, metric: roll_err_max_deg, sea: transition_sea.yaml, paper_sea: 5.3}
  - {id: transition.yaw_err_max_deg, metric: yaw_err_max_deg, sea: transition_sea.yaml, paper_sea: 3.8}
  # Table I's hover and cruise currents: not experiments of the paper, checks of the model. Agreement
  # within 15 %: Table I rounds to 1 A, and its battery's state of charge is not given.
  - {id: cruise.hover_battery_a_mean, metric: hover_battery_a_mean, sea: cruise_sea.yaml, paper_sea: 12.0,
     agree_within: 0.15}
  - {id: cruise.battery_a_mean, metric: battery_a_mean, sea: cruise_sea.yaml, paper_sea: 9.0, agree_within: 0.15,
     why: "Level flight at Table I's 9 m/s cruise speed takes 18.9 A here, 1.5x the hover current, where the
       paper's aircraft needs 9 A, 0.75x its 12 A hover (which the model matches: 12.5 A). The position
       loop finds the trim at pitch -42 deg (the wing 48 deg to the flow, post-stall), thrust 20.5 N of the
       22 N weight: the estimated wing (0.31 m2 with canard and elevons, chord 0.22 m from photos, docs/airframe.md)
       carries little at 9 m/s, and the cyclic holds its nose-down moment at A 0.09-0.1 of A_max 0.1. It is
       the gap under the transition's: level flight at 9 m/s on the wing alone needs C_L ~1.4 on this area,
       twice the model's maximum (0.68). A larger wing with the same polar makes cruise and transition worse
       (chord 0.30 m: 25-28 A, pitch_min -69 to -80 deg; docs/flight.md): it takes the real wing's area and
       maximum lift together, which the paper does not give. hongsim gap --metrics measured/table1_cruise.yaml
       (docs/validation.md): no library entry within its physical range explains it (verdict unexplained; the
       best single ones, the centre of mass 2.5 cm aft and the chord 0.18 m, both on their bounds, leave the
       cruise 8 sigma off)."}

