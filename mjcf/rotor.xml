<mujoco>
  <!-- The Hong He swashplateless propulsion unit: one definition shared (via <include>) by
       hong_he.xml and test_stand.xml. MJCF can include a file only once and has no name
       prefixing, so the rotor *bodies* are written out in each model using these classes;
       tests/model_test.cpp asserts every rotor in both models is identical.

       Hub frame (non-rotating reference at spin angle 0): z = thrust direction, blade 1
       along +x, blade 2 along -x. Blade frame: x = span outward, z = thrust direction.
       Spin direction = sign of the spin joint axis along hub z (rotor1 +1 = CCW seen from
       the thrust side). -->
  <default>
    <default class="rotor">
      <geom contype="0" conaffinity="0" group="1" rgba=".55 .55 .6 1"/>
      <!-- Shaft hinge. armature = motor bell (rotor) inertia, estimated for the T-Motor
           MN5006: steel back-iron ring 37 g at r=26.8 mm (2.66e-5), N52 magnets 14 g at
           r=25 mm (0.88e-5), cap and shaft (0.2e-5) => 3.7e-5 kg m^2. -->
      <default class="rotor_spin">
        <joint type="hinge" armature="3.7e-5" damping="0" limited="false"/>
      </default>
      <!-- Central swashplateless hub with its bearings: 30 g aluminium/nylon, r = 16 mm
           (estimate from the paper's Fig. 2 proportions). -->
      <default class="rotor_hub">
        <geom type="cylinder" size="0.016 0.009" mass="0.030"/>
      </default>
      <!-- Passive skewed hinge, skew d = 45 deg from the shaft (HKU PULSAR hub bore 45.0 deg;
           NTNU rotor URDF axes (+-0.707, 0, +-0.707)). In the blade frame the axis is
           (sin d, 0, -cos d) for blade 1 and (sin d, 0, +cos d) for blade 2 - the same line
           through the hub - so lagging raises blade 1's pitch and lowers blade 2's, and a
           once-per-revolution lag makes a steady thrust difference across the disc. With one
           axis for both (a "symmetric" hub) the blades change pitch together: thrust
           oscillates and no cyclic moment appears.
           Stops +-20 deg (DESIGN 4.2). Limit solref 0.0002 s (= 2 dt, MuJoCo's safe minimum)
           with a hard solimp so a stop never lets the hinge pass by more than 1 deg.
           frictionloss: ball + thrust bearings of the improved hub (paper II-B), mu ~ 0.0015
           on the ~260 N centrifugal load at a 4 mm bore radius => 1.5e-3 N m.
           damping: grease film, estimate 1e-5 N m s/rad. -->
      <default class="blade_hinge">
        <joint type="hinge" limited="true" range="-20 20"
               damping="1e-5" frictionloss="1.5e-3"
               solreflimit="0.0002 1" solimplimit="0.99 0.9999 0.0005"/>
        <default class="blade1_hinge"><joint axis="0.70710678 0 -0.70710678"/></default>
        <default class="blade2_hinge"><joint axis="0.70710678 0 0.70710678"/></default>
      </default>
      <!-- Blade body = side hub (blade grip with its ball and thrust bearings, 6 g, estimate)
           + a 15-inch-class folding carbon blade of 11 g (DESIGN 4.2: 9-13 g), root-heavy:
           6.5 g over the inner 56 mm, 4.5 g over the outer 102 mm. The hinge sits 18 mm
           from the shaft (DESIGN: 15-20 mm), so the tip is at 0.19 m. Geoms are flat
           boxes; the built-in twist is aerodynamic (blade_element.*), not geometric. -->
      <default class="blade_grip">
        <geom type="box" size="0.007 0.007 0.005" pos="0.007 0 0" mass="0.006" rgba=".3 .3 .35 1"/>
      </default>
      <default class="blade_root">
        <geom type="box" size="0.028 0.016 0.003" pos="0.042 0 0" mass="0.0065" rgba=".12 .12 .12 1"/>
      </default>
      <default class="blade_tip">
        <geom type="box" size="0.051 0.012 0.0015" pos="0.121 0 0" mass="0.0045" rgba=".12 .12 .12 1"/>
      </default>
    </default>
    <!-- ctrl = shaft torque in N m, written each physics step by the motor_esc effect. -->
    <default class="rotor_motor">
      <motor gear="1" ctrllimited="false"/>
    </default>
  </default>

  <custom>
    <!-- Blade-element rotor aerodynamics (src/physics/blade_element_rotor.*). -->
    <numeric name="blade_element.enabled" data="1"/>
    <numeric name="blade_element.n_elements" data="10"/>
    <!-- Rotor radius 0.19 m: 15-in class, as the 0.379 m hinged rotor whose k_T/k_Q are
         the calibration target (DESIGN 4.2), and matching 27.6 N max thrust (Table I). -->
    <numeric name="blade_element.tip_radius" data="0.19"/>
    <!-- Aerodynamic root: blade section starts outside the grip (estimate). -->
    <numeric name="blade_element.root_radius" data="0.035"/>
    <!-- Planform, linear taper (estimate from 15x5 carbon blades: 32 mm near root, 16 mm tip). -->
    <numeric name="blade_element.chord_root" data="0.032"/>
    <numeric name="blade_element.chord_tip" data="0.016"/>
    <!-- Built-in twist: helical, geometric pitch 5 in = 0.127 m (15x5 class), plus a
         collective offset for calibration to k_T = 3.9e-5 N/(rad/s)^2 (docs/calibration.md):
         the uncalibrated geometry already gives 3.93e-5, so the offset stays 0. -->
    <numeric name="blade_element.geometric_pitch" data="0.127"/>
    <numeric name="blade_element.collective_offset_deg" data="0"/>
    <!-- Section polar for Re ~ 1e5 cambered thin sections (Selig low-Re data class):
         cl = cl0 + cl_alpha*alpha before stall, flat plate after, blended over stall_width.
         cd0/cd2 are calibrated to the measured k_Q = 8.0e-7 N m/(rad/s)^2 (docs/calibration.md):
         they also carry what uniform-inflow BET misses (non-uniform induced power, hub and
         grip drag); cd0 = 0.03 is at the high end of low-Re section data. -->
    <numeric name="blade_element.cl0" data="0.35"/>
    <numeric name="blade_element.cl_alpha" data="5.3"/>
    <numeric name="blade_element.alpha_stall_deg" data="12"/>
    <numeric name="blade_element.stall_width_deg" data="3"/>
    <numeric name="blade_element.cd0" data="0.03"/>
    <numeric name="blade_element.cd2" data="1.6"/>
    <numeric name="blade_element.cd90" data="1.8"/>
    <!-- Prandtl tip loss on (1) / off (0). -->
    <numeric name="blade_element.tip_loss" data="1"/>

    <!-- Induced inflow: model 1 = uniform momentum theory (quasi-static),
         2 = Pitt-Peters dynamic inflow (uniform + first harmonics). -->
    <numeric name="induced_inflow.enabled" data="1"/>
    <numeric name="induced_inflow.model" data="2"/>

    <!-- Cheeseman-Bennett ground effect on the induced velocity; the height is clamped at
         min_height_ratio * R where the formula stops being meaningful. -->
    <numeric name="rotor_ground_effect.enabled" data="1"/>
    <numeric name="rotor_ground_effect.min_height_ratio" data="0.5"/>

    <!-- Motor and ESC: T-Motor MN5006 KV450 + T-Motor F35A (paper, Table I). -->
    <numeric name="motor_esc.enabled" data="1"/>
    <numeric name="motor_esc.kv_rpm_per_v" data="450"/>
    <!-- Winding (~0.12 ohm, MN5006-class estimate) + F35A FETs, current shunt and 0.4 m of
         leads (~0.04 ohm): gives 29.7 N at full throttle vs the paper's 27.6 N (T/W 2.5). -->
    <numeric name="motor_esc.resistance_ohm" data="0.16"/>
    <!-- Phase inductance, estimate for a 50 mm outrunner. -->
    <numeric name="motor_esc.inductance_h" data="4e-5"/>
    <!-- No-load current (MN5006 datasheet class: ~0.5 A at 10 V). -->
    <numeric name="motor_esc.no_load_current_a" data="0.5"/>
    <!-- F35A: 35 A continuous, 45 A burst: the ESC limits motor current at the burst rating. -->
    <numeric name="motor_esc.current_limit_a" data="45"/>
    <!-- DShot600 frame 26.7 us (paper) + ESC input processing (estimate 23 us). -->
    <numeric name="motor_esc.latency_s" data="5e-5"/>

    <!-- AS5600 magnetic encoder read as 910 Hz PWM (paper): 12 bit; calibrated offset leaves
         a residual error (estimate); pwm_latency 1 = the angle becomes available at the
         PWM falling edge, (128 + 4095*angle/2pi)/4351 of a frame after it was sampled. -->
    <numeric name="encoder.rate_hz" data="910"/>
    <numeric name="encoder.bits" data="12"/>
    <numeric name="encoder.offset_residual_deg" data="0.5"/>
    <numeric name="encoder.pwm_latency" data="1"/>
    <!-- AS5600 slow filter (src/sensors/encoder.h): the chip's output lags the magnet by its
         filter's step-response delay, datasheet SF settings 2x/4x/8x/16x = 0.286/0.55/1.1/
         2.2 ms; range 0 .. 2.5 ms covers all. 0 (off) keeps the model as calibrated, with the
         delay taken as absorbed by the PWM latency compensation. -->
    <numeric name="encoder.filter_delay_s" data="0"/>

    <!-- Named effects whose value here is "absent" (no .enabled switch; the gap workflow's
         candidates, docs in src/sim/params.cpp). -->
    <!-- Blade hinge bearing friction (physics/blade_hinge_friction.h): written into every
         blade hinge's dof_frictionloss at Simulation construction, so it MUST equal the
         frictionloss of the blade_hinge class above (tests/physics_blade_hinge_friction_test.cpp).
         Range 0 .. 0.02 N m: frictionless to dry/contaminated grip bearings (mu ~ 0.02 on
         the ~260 N centrifugal load at 4 mm), estimate. -->
    <numeric name="blade_hinge.frictionloss_nm" data="1.5e-3"/>
    <!-- Mass imbalance of rotor 1 (physics/blade_mass_imbalance.h): a point mass on blade 1
         at its centre of mass. Range 0 .. 4 g: blade-to-blade mass spread of folding carbon
         props (~0.5 g) up to repair tape or a mis-assembled grip screw set, ~1/4 of the 17 g
         blade body; estimate. -->
    <numeric name="blade_mass_imbalance.delta_kg" data="0"/>
    <!-- Blade flap compliance (physics/blade_flap.h; issue 13 §4): off = rigid blades, the
         bundled default (docs/hinge_dynamics.md §4 compares). On (1), each blade gets a spring
         hinge at its root about its chordwise axis, outboard of the lead-lag hinge (the model
         variant is generated when the MJCF is loaded, sim/blade_flap_model.h). Stiffness: a
         solid carbon section of this planform (chord 32 mm, 2-4 mm thick at the root, E ~ 70
         GPa) under the hover load (5.5 N over 0.15 m) bends by a root angle of 0.2-1.7 deg:
         25-200 N m/rad, 50 taken (estimate). Damping: 2 % of critical on the blade's flap
         inertia about the root, 8.2e-5 kg m^2: 2 * 0.02 * sqrt(50 * 8.2e-5) = 2.6e-3. -->
    <numeric name="blade_flap.enabled" data="0"/>
    <numeric name="blade_flap.stiffness_nm_rad" data="50"/>
    <numeric name="blade_flap.damping_nms_rad" data="2.6e-3"/>
    <!-- Lift lost by damaged (chipped, nicked) blades, per rotor (physics/blade_element_rotor.h):
         range 0 .. 0.5 (a tip missing), estimate. -->
    <numeric name="rotor_thrust_loss.fraction" data="0 0"/>
  </custom>
</mujoco>
