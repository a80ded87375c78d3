# The gap workflow's effect library (issue 12, DESIGN §9): the candidate missing effects
# `hongsim gap` can name. Each entry is a real, switchable, parameterised piece of the
# simulator; its `parameters` are <custom> parameters of the model (src/sim/params.cpp), set
# through a model overlay. Per parameter:
#   key      <effect>.<parameter>, as in a model overlay
#   absent   the value that means "not there": the bundled model's value where the model
#            already carries the effect at a nominal value, else the value that switches it off
#   range    the physically plausible values, for every component (the fit is bounded by it,
#            `gap-eval` draws hidden values from it)
#   fit      false: held at the model's value, written to the overlay but not fitted
#   components  the indices of a vector's components that are fitted (default all); the
#            others are held at their absent values
# `experiments`: scenarios and stand protocols (under scenarios/; protocols under stand/) that
# excite the effect, the first one being where `gap-eval` hides it. `separates`: why these
# experiments tell it from its neighbours.
entries:
  - name: esc_lag
    description: first-order lag of the ESC between the throttle command and the applied voltage (firmware throttle filtering)
    source: BLHeli_32 / AM32 throttle smoothing and PX4 THR_MDL_FAC-era ESCs, time constants of 5-50 ms reported on hobby ESCs; 0-60 ms (issue 12)
    parameters:
      - {key: esc_lag.tau_s, absent: 0, range: [0, 0.06]}
    # CEA first: under SEA the lag also filters the once-per-revolution throttle modulation the
    # cyclic comes from (at 90 rev/s a 15 ms lag passes 1/8.5 of it, 83 deg late), and every
    # hidden value >= 15 ms drawn on the SEA flight lost the aircraft (docs/gap.md)
    experiments: [stand/ident_stand.yaml, gap/ident_hover_cea.yaml, gap/ident_hover_sea.yaml]
    separates: the climb step's thrust response (U vs rotor_speed) lags; a slow servo only moves the elevons

  - name: encoder_delay
    description: extra delay of the rotor-angle reading (AS5600 slow filter), which shifts the cyclic's phase by omega times the delay
    source: AS5600 datasheet (ams, rev 1-06), slow-filter settings SF = 16x/8x/4x/2x with step response 2.2/1.1/0.55/0.286 ms; 0-2.5 ms
    parameters:
      - {key: encoder.filter_delay_s, absent: 0, range: [0, 0.0025]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml]
    separates: the moment turns by omega tau, growing with rotor speed (the stand's cyclic at 362 and 783 rad/s, the climb) where a fixed offset does not

  - name: command_latency
    description: transport delay between the mixer's throttle command and the voltage the motor sees (output scheduling, DShot frame, ESC input processing), which shifts the cyclic's phase by omega times the delay and delays every thrust change
    source: DShot600 frame 26.7 us + ESC processing (bundled 0.05 ms, paper); an output driver or ESC firmware that buffers a frame, and PULSAR's commented-out lag law (lawrence-cn/PULSAR_PX4, swashplateless driver, rpm * 0.0228 - 41.965 deg = 3.8 ms of delay), put the whole chain at up to a few ms; 0-5 ms (estimate)
    parameters:
      - {key: motor_esc.latency_s, absent: 0.00005, range: [0, 0.005]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml]
    separates: the thrust response to a throttle step starts late by the delay (U vs rotor_speed); an encoder delay turns the cyclic alike but leaves the collective on time

  - name: encoder_offset
    description: residual encoder mounting offset after calibration, which rotates the cyclic moment's axis
    source: PULSAR calibration of the AS5600 zero on a 6-axis stand; a residual of a few degrees (12-bit quantisation 0.09 deg, magnet placement); -10..10 deg catalogue, bundled 0.5 deg
    parameters:
      - {key: encoder.offset_residual_deg, absent: 0.5, range: [-8, 8]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml]
    separates: the moment axis turns by the same angle at every rotor speed

  - name: com_offset
    description: centre of mass away from the body origin (payload placement, battery position)
    source: +-2 cm is a battery shifted by half its length on a 2.25 kg airframe; bundled -2 mm along x (docs/airframe.md)
    parameters:
      - {key: com_offset.offset_B_m, absent: [-0.002, 0, 0], range: [-0.02, 0.02]}
    # the trim flight first: with an offset of 1.7 cm the identification hover's 0.5 m steps
    # saturate the cyclic (SEA) or the elevons (CEA), and the record then parts from its model
    # by noise alone 4-50x more than the floor says (docs/gap.md, session 10)
    experiments: [gap/ident_trim_sea.yaml, gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: a constant trim moment in hover proportional to thrust; a gyro bias shows in the rate channels instead

  - name: hinge_friction
    description: blade-hinge bearing friction, which resists the lead-lag motion the cyclic moment comes from
    source: ball + thrust bearings mu ~ 0.0015 (bundled 1.5e-3 N m); a plain bushing or a tight grip 5-10x more; 0-0.02 N m
    parameters:
      - {key: blade_hinge.frictionloss_nm, absent: 0.0015, range: [0, 0.02]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml]
    separates: only the SEA pitch authority changes; the CEA flight is blind to it

  - name: blade_mass_imbalance
    description: one blade heavier than the other (rotor 1), a once-per-revolution vibration
    source: a chipped tip or a lost balance patch on 9-13 g blades; 0-4 g
    parameters:
      - {key: blade_mass_imbalance.delta_kg, absent: 0, range: [0, 0.004]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: vibration level in the accelerometer at rotor 1's speed; nothing in the trim

  - name: rotor_thrust_loss
    description: damaged or chipped blades, the lift of one rotor's blades scaled down
    source: NTNU hinged-rotor tests lose 10-19 % thrust at high amplitude; a chipped tip a few to 20 %; 0-0.3 per rotor
    parameters:
      - {key: rotor_thrust_loss.fraction, absent: [0, 0], range: [0, 0.3]}
    experiments: [gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: the two rotors' throttles split (roll trim) and the weak rotor's speed rises for its thrust

  - name: battery_resistance
    description: internal resistance of an aged pack, which sags the voltage under load
    source: 6S 2600 mAh new ~20-40 mOhm (bundled 0.04), aged 2-4x; 0.02-0.2 Ohm
    parameters:
      - {key: battery.internal_resistance_ohm, absent: 0.04, range: [0.02, 0.2]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: battery_v falls with battery_a; a mass error raises battery_a without the extra sag

  - name: motor_kv
    description: the motor's speed constant off its label (magnet strength, winding tolerance)
    source: T-Motor MN5006 KV450 (rotor.xml); hobby outrunners measure within a few to 7 % of their label; 420-480 rpm/V
    parameters:
      - {key: motor_esc.kv_rpm_per_v, absent: 450, range: [420, 480]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_cea.yaml]
    separates: the rotor speed per volt moves at every throttle and the torque per amp with it; a resistance only matters under load

  - name: motor_winding_resistance
    description: winding, ESC and lead resistance off the estimate, or a winding hot after a long hover
    source: rotor.xml 0.16 ohm = MN5006-class winding ~0.12 ohm (estimate) + F35A FETs, shunt and leads ~0.04 ohm; copper +0.39 %/K (a winding 100 K hot adds ~0.05 ohm); 0.12-0.24 ohm
    parameters:
      - {key: motor_esc.resistance_ohm, absent: 0.16, range: [0.12, 0.24]}
    experiments: [stand/ident_stand.yaml, gap/ident_hover_cea.yaml]
    separates: the rotor speed per throttle falls with the motor's current while battery_v does not sag; a pack's resistance sags battery_v

  - name: elevon_ground_effect
    description: loss of elevon authority near the ground, where the floor stops the slipstream under the elevons (the paper's take-off story)
    source: paper SI/SIV-A after Baker et al. 1970; k = 1 by no-penetration, h0 ~ 0.87 D from impingement-zone thickness (Beltaos & Rajaratnam 1974); mjcf/airframe_aero.xml
    parameters:
      - {key: elevon_ground_effect.k, absent: 0, range: [0, 1]}
      # held: on a take-off k and h0 move the same pitch error (the loss is only felt below
      # ~1 D); k is the one the take-off identifies
      - {key: elevon_ground_effect.h0, absent: 0.87, range: [0.3, 1.5], fit: false}
    experiments: [takeoff_att_cea_ground.yaml, takeoff_att_cea_pedestal.yaml]
    separates: the pitch error is there on the floor and gone on the pedestal and in the air

  - name: servo_rate_limit
    description: a slower elevon servo than assumed
    source: KST DS215MG 0.06 s/60 deg at 8.4 V = 1000 deg/s (bundled 750 deg/s under load); worn or under-volted 150-750 deg/s
    parameters:
      - {key: servo.rate_limit_deg_s, absent: 750, range: [150, 750]}
    # the doublets first: the identification hover's gentle elevon demands left a hidden rate
    # limit 1.1-1.8x the floor (docs/gap.md, session 9)
    experiments: [gap/ident_doublets_cea.yaml, gap/ident_hover_cea.yaml]
    separates: the elevon channels lag only on fast commands (the doublets' edges); a backlash acts on every reversal

  - name: servo_backlash
    description: play in the elevon linkage (a deadband in the servo's response)
    source: KST DS215MG deadband 1 us ~ 0.1 deg (bundled); worn clevises and horn 0.5-3 deg
    parameters:
      - {key: servo.deadband_deg, absent: 0.1, range: [0.1, 3.0]}
    experiments: [gap/ident_doublets_cea.yaml, gap/ident_hover_cea.yaml]
    separates: a lag of the elevons' response at every reversal, whatever its size; a rate limit acts on large, fast ones
    not_identifiable: >-
      a play turns the servo command's dither into a random limit cycle. On the CEA doublets the
      model at the hidden deadband leaves 1.5x the floor and the cost is flat over 1.3-2.4 deg
      (hidden 1.41 / 2.36 / 2.45 deg fitted 0.92 / 1.68 / 1.66, sessions 10-14); equation
      error, the servos driven by the logged commands, fits 1.95 for 2.45 deg, because the 200 Hz
      log has lost the 1 kHz dither the play absorbs; a hidden 1.04 deg stays under the floor
      (p = 0.017). It needs the servos' positions, or their commands at 1 kHz, in the log

  - name: gyro_bias
    description: uncalibrated gyro offset, in addition to the IMU's random turn-on bias
    source: ICM-20689 / BMI055 (Pixhawk 4 mini) zero-rate offset +-1..3 deg/s uncalibrated, i.e. up to 0.05 rad/s
    parameters:
      - {key: imu.gyro_bias_rad_s, absent: [0, 0, 0], range: [-0.05, 0.05]}
    experiments: [gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: the logged rates are offset while the attitude holds; a CG offset moves the moment demand instead

  - name: steady_wind
    description: a constant wind the experiment did not record (world frame)
    source: indoor drafts and outdoor light air; 0-3 m/s per axis for a hover test
    parameters:
      - {key: wind.steady_m_s, absent: [0, 0, 0], range: [-3, 3]}
    experiments: [gap/ident_wind_sea.yaml, gap/ident_hover_sea.yaml]
    separates: the tilt into the wind turns with the world frame, not the body; drag grows with airspeed

  - name: mass_error
    description: payload heavier than the model, added at the centre of mass
    source: cables, mounts and a heavier LiDAR bracket; 0-0.4 kg on 2.25 kg (catalogue to 1 kg)
    parameters:
      - {key: mass_error.delta_kg, absent: 0, range: [0, 0.4]}
    experiments: [gap/ident_hover_sea.yaml, gap/ident_hover_cea.yaml]
    separates: the hover throttle and current rise on both rotors alike; no trim moment

  # The airframe in fixed-wing flight (issue 14, case B): every size and polar value of the wing
  # is an estimate (docs/airframe.md), so each is a candidate for what Table I's 9 A cruise says
  # the model lacks. Excited by the 9 m/s cruise and the transition, not by hover. The wing's
  # place along the body is the centre of mass's (com_offset_z): the balance sets the margin.
  - name: wing_chord
    description: the main wing's chord, i.e. its area at Table I's span, with the elevons on its trailing edge, its mass and the balance kept (a model variant generated from the MJCF, sim/wing_chord_model.h)
    source: bundled 0.22 m, read off the paper's photographs as span:chord ~4.9:1 (mjcf/hong_he.xml); perspective and reading error of +-20 % give 0.18-0.27 m (estimate)
    parameters:
      - {key: wing_aero.wing.chord, absent: 0.22, range: [0.18, 0.27]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: lift and induced drag at every speed scale with the area, the lift slope falls with the aspect ratio; a stall or camber change acts at high or every incidence alone

  - name: com_offset_z
    description: the centre of mass along the body (z, towards the tail), i.e. the static margin in wing-borne flight (along the thrust in hover, where it hardly shows)
    source: bundled at the layout's ~10 %-chord margin ahead of the neutral point (mjcf/hong_he.xml); flying wings balance at 10-25 % of the chord, a battery slid by a third of its length is 2.3 cm; +-2.5 cm (estimate)
    parameters:
      - {key: com_offset.offset_B_m, absent: [-0.002, 0, 0], range: [-0.025, 0.025], components: [2]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: the elevon trim in cruise moves with the dynamic pressure, and with it the trim drag; no trim moment in hover (com_offset's x is the hover's)

  - name: wing_stall
    description: the main wing's stall angle, i.e. its maximum lift (and where the flat-plate branch takes over)
    source: bundled 14 deg for a thin section at Re ~1.3e5 (9 m/s, 0.22 m); low-Re sections stall at 10-14 deg, parts of the wing in the slipstream later (delayed separation); 10-20 deg
    parameters:
      - {key: wing_aero.wing.alpha_stall_deg, absent: 14, range: [10, 20]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: lift near and past stall only (cruise trim at high incidence, the transition's end); the linear range is unchanged

  - name: wing_camber
    description: the main wing's section lift at zero incidence (camber), which raises its maximum lift
    source: bundled 0 (symmetric section, an estimate); cambered low-Re sections (2-4 % camber) have cl0 0.2-0.5; 0-0.5
    parameters:
      - {key: wing_aero.wing.cl0, absent: 0, range: [0, 0.5]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: lift at every incidence rises by the same amount, with a nose-down pitching trim

  - name: wing_profile_drag
    description: the main wing's profile drag at zero lift (surface finish, gaps, the motor pods' interference)
    source: bundled 0.02; low-Re wings 0.01-0.04 (Selig's low-speed airfoil data); 0.008-0.05
    parameters:
      - {key: wing_aero.wing.cd0, absent: 0.02, range: [0.008, 0.05]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: the power needed at speed; lift and the trim are unchanged

  - name: jet_lift
    description: the share of the slipstream's momentum the wing turns into lift (jet-flap / deflected-slipstream augmentation)
    source: bundled 0.5 (estimate, docs/aerodynamics.md); deflected-slipstream wing tests (Kuhn & Draper, NACA TR 1263) span roughly 0.2-1; 0.2-1.0
    parameters:
      - {key: propwash.jet_lift_factor, absent: 0.5, range: [0.2, 1.0]}
    experiments: [transition_sea.yaml, cruise_sea.yaml]
    separates: lift grows with thrust at low speed (the transition), less in cruise where the freestream dominates

  - name: canard_incidence
    description: the canard's incidence, as its section lift at zero body incidence (cl0 = cl_alpha x incidence)
    source: bundled 0 (set at zero incidence, an estimate); +-5 deg of rigging on a 5.5 /rad section is +-0.48; -0.5..0.5
    parameters:
      - {key: wing_aero.canard.cl0, absent: 0, range: [-0.5, 0.5]}
    experiments: [cruise_sea.yaml, transition_sea.yaml]
    separates: a pitch trim moment that grows with the dynamic pressure; little lift
