<mujoco model="hong_he">
  <!-- Hong He, the dual-rotor canard tail-sitter of the paper (Table I: 2.25 kg with battery,
       1.07 m span, 6S 2600 mAh), with jointed swashplateless hubs (rotor.xml), standing on its
       landing gear in the lab (scene_lab.xml) next to the lifted pedestal (pedestal.xml).
       Every mass, size and position below that the paper does not give is an estimate; each
       is explained here and tabulated in docs/airframe.md.

       Body frame (paper, DESIGN 4.1) = frame of body `airframe`: origin at the centre of mass
       of the whole aircraft (hubs and blades included, joints at 0), x normal to the main-wing
       plane, y along the span (rotor 1 and elevon 1 on +y), z towards the tail. In hover the
       tail points down (body z = world -z) and the thrust is along body -z.

       Layout along z (towards the tail), from the nose:
         -0.271 .. -0.180  Livox AVIA in the nose, looking forward (-z)
         -0.175 .. -0.075  canard (in front of the rotor discs, see below)
         -0.035            rotor hubs / disc plane, at y = +-0.26
         -0.024 ..  0.000  motor stators, then motor mounts into the wing leading edge
          0.010 ..  0.230  main wing (chord 0.22)
          0.230 ..  0.290  elevons, hinged at the main-wing trailing edge
          0.340            landing-gear foot bottoms (standing: 5 cm below the elevons)
       Why the hubs are at z = -0.035 and not further forward: for a canard layout to be
       statically stable in fixed-wing flight the centre of mass must lie ahead of the neutral
       point. With the canard's area ~0.18 of the total (0.05 m^2 vs 0.235 m^2) and its quarter
       chord 0.215 m ahead of the main wing's, the neutral point is ~1.6 cm behind the main-wing
       leading edge; a ~10 %-chord margin puts the centre of mass ~1 cm ahead of the leading
       edge. The discs sit 4.5 cm in front of the leading edge (clearance, see rotors), which
       lands them 3.5 cm ahead of the centre of mass. -->
  <include file="environment.xml"/>
  <include file="rotor.xml"/>
  <include file="powertrain.xml"/>
  <include file="avionics.xml"/>
  <include file="mixer.xml"/>
  <include file="scene_lab.xml"/>
  <include file="pedestal.xml"/>
  <!-- Strip-theory wing/canard/elevon aerodynamics, propwash, elevon ground effect. -->
  <include file="airframe_aero.xml"/>

  <compiler angle="degree" autolimits="true"/>
  <!-- hongsim's effect state (sim/state_layout.h); each rotor's ESC command delay line
       takes latency / dt slots. -->
  <size nuserdata="512"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
    <headlight ambient=".25 .25 .25" diffuse=".35 .35 .35" specular=".05 .05 .05"/>
  </visual>
  <!-- Free-camera start in mujoco-simulate: centred on the aircraft on the ground. -->
  <statistic center="0 0 0.5" extent="1.5"/>

  <default>
    <!-- Every airframe geom is visual/inertial only: contype = conaffinity = 0, so the
         only contacts in the model are the landing-gear feet against floor and pedestal. -->
    <default class="airframe">
      <geom contype="0" conaffinity="0" group="0" rgba=".92 .92 .9 1"/>
      <!-- Feet: rubber-capped 3D-printed feet on a lab floor (friction 0.8, estimate).
           solref 0.02 s, MuJoCo's default: a stiffer 0.005 s let a rotor spin-up on the
           ground (the blade stops' tilting impulse rocking the gear) produce a spurious
           friction impulse that spun the airframe at 13 rad/s with no warning; at rest the
           feet sink 0.06 mm. -->
      <default class="landing_gear">
        <geom type="sphere" size="0.012" contype="1" conaffinity="1" condim="3"
              friction="0.8 0.005 0.0001" solref="0.02 1" rgba=".15 .15 .15 1"/>
      </default>
      <!-- Carbon rod struts carrying the feet: not colliding (only the feet touch). -->
      <default class="gear_strut">
        <geom type="capsule" size="0.005" rgba=".15 .15 .15 1"/>
      </default>
      <!-- Elevon hinge: servo horn + pushrod + hinge tape. damping 0.02 N m s/rad critically
           damps the kp = 5 N m/rad position servo on the elevon's hinge inertia
           (I = m c^2/3 = 0.015 * 0.06^2 / 3 = 1.8e-5 kg m^2; 2 sqrt(kp I) = 0.019). -->
      <default class="elevon_hinge">
        <joint type="hinge" axis="0 1 0" range="-30 30" damping="0.02"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Standing on the gear: quat (0 1 0 0) = 180 deg about x, so body z = world -z (tail
         down), body y = world -y, body x = world x; pos z 0.34 = foot bottom (body z 0.34)
         exactly on the floor. -->
    <body name="airframe" pos="0 0 0.34" quat="0 1 0 0" childclass="airframe">
      <freejoint name="airframe_free"/>

      <!-- IMU (Pixhawk 4 mini's, referred to the centre of mass; the flight controller itself
           is 15 cm aft, see below; a lever-arm effect can be added by moving this site). -->
      <site name="imu" pos="0 0 0" size="0.008" rgba="1 .2 .2 1" group="3"/>

      <!-- Main wing: span 1.07 m (Table I). Chord 0.22 m (estimate from the photos' span:chord
           proportion, ~4.9:1) plus the elevons aft of it. Foam core with a 3D-printed spar
           and skins (paper II-A "formed wings and 3D printed materials"): 0.30 kg, estimate
           (EPO/EPP ~30-40 kg/m^3 at ~11 % thickness gives ~0.2 kg, plus spar and ribs).
           Thickness 24 mm (11 % of chord). Uniform box: MuJoCo's inertia from mass + size. -->
      <geom name="main_wing" type="box" size="0.012 0.535 0.11" pos="0 0 0.12" mass="0.300"/>

      <!-- Canard: span 0.50 m, chord 0.10 m (estimates from the photos: roughly half the span
           and half the chord of the main wing), foam, 0.060 kg (estimate, same areal density
           as the main wing without its spar load). Its half span (0.25 m) overlaps the rotor
           discs (0.07..0.45 m), so it is placed wholly IN FRONT of the disc plane: trailing
           edge at z = -0.075, 4 cm ahead of the disc at z = -0.035; 3.2 cm remain after a
           blade's out-of-plane excursion at a hinge stop (0.5 cm at the tip: the mirrored
           skew hinges move one blade towards the canard and the other towards the wing)
           and the blade's 3 mm half thickness. -->
      <geom name="canard" type="box" size="0.006 0.25 0.05" pos="0 0 -0.125" mass="0.060"/>

      <!-- Fuselage pod on the centre line: 3D-printed PLA/Nylon shell and frame, the remainder
           of the 2.25 kg budget after every listed component: 0.103 kg (+ 2 x 10 g motor
           mounts below). z from -0.18 (nose, LiDAR mount) to 0.25 (above the floor when
           standing). Half width 35 mm: the blade tips pass 70 mm from the centre line
           (0.26 - 0.19), leaving 3.5 cm. -->
      <geom name="fuselage" type="box" size="0.03 0.035 0.215" pos="0 0 0.035" mass="0.103" rgba=".8 .8 .82 1"/>

      <!-- Livox AVIA LiDAR: 0.498 kg, 91 x 61.2 x 64.8 mm (Livox spec), in the nose looking
           forward (-z, the flight direction in fixed-wing mode): 91 mm along z, 61.2 along y,
           64.8 along x. -->
      <geom name="lidar" type="box" size="0.0324 0.0306 0.0455" pos="0 0 -0.2255" mass="0.498" rgba=".25 .25 .28 1"/>

      <!-- 6S 2600 mAh LiPo (Table I): 0.400 kg, ~136 x 43 x 45 mm (35C-class packs of this
           capacity, estimate). In the pod, long side along z, sticking out of the +x face by
           11 mm. Its z and x positions are the trim that puts the centre of mass at the
           origin (the real pack slides on a strap for the same reason). -->
      <geom name="battery" type="box" size="0.0225 0.0215 0.068" pos="0.0187 0 0.062" mass="0.400" rgba=".2 .35 .75 1"/>

      <!-- DJI Manifold 2-C: 0.205 kg, 91 x 61 x 35 mm (DJI spec), on the pod's -x face. -->
      <geom name="computer" type="box" size="0.0175 0.0305 0.0455" pos="-0.0475 0 0.100" mass="0.205" rgba=".15 .15 .15 1"/>

      <!-- Pixhawk 4 mini (37 g, 38 x 55 x 15.5 mm, Holybro spec) + receiver (~8 g) + wiring and
           connectors (~15 g): 0.060 kg, estimate; on the pod's +x face, aft. -->
      <geom name="flight_controller" type="box" size="0.008 0.0275 0.019" pos="0.038 0 0.150" mass="0.060" rgba=".1 .1 .1 1"/>

      <!-- T-Motor MN5006 KV450 stators (+ motor frame and cables): 0.163 kg each, the whole motor
           mass (the bell's inertia is the spin joint's armature, rotor.xml). Same geom as
           test_stand.xml: 56 mm diameter, 24 mm long, centred 23 mm behind the hub (towards
           +z), i.e. between the hub and the motor mount. -->
      <geom name="motor1_stator" type="cylinder" size="0.028 0.012" pos="0  0.26 -0.012" mass="0.163" rgba=".2 .2 .25 1"/>
      <geom name="motor2_stator" type="cylinder" size="0.028 0.012" pos="0 -0.26 -0.012" mass="0.163" rgba=".2 .2 .25 1"/>
      <!-- 3D-printed motor mounts from the stator back face into the wing leading edge:
           10 g each (estimate; part of the structure budget). -->
      <geom name="motor1_mount" type="cylinder" size="0.018 0.015" pos="0  0.26 0.015" mass="0.010" rgba=".8 .8 .82 1"/>
      <geom name="motor2_mount" type="cylinder" size="0.018 0.015" pos="0 -0.26 0.015" mass="0.010" rgba=".8 .8 .82 1"/>

      <!-- T-Motor F35A 3-6S ESCs: ~0.010 kg each with leads (estimate: ~7 g board + wires), in
           the wing behind each motor. -->
      <geom name="esc1" type="box" size="0.006 0.012 0.02" pos="0  0.26 0.060" mass="0.010" rgba=".1 .1 .1 1"/>
      <geom name="esc2" type="box" size="0.006 0.012 0.02" pos="0 -0.26 0.060" mass="0.010" rgba=".1 .1 .1 1"/>

      <!-- KST DS215MG V3.0 wing servos: 0.020 kg each (estimate for this servo class), flat
           in the wing 3 cm ahead of the hinge, inboard end of each elevon. -->
      <geom name="servo1" type="box" size="0.006 0.0118 0.0125" pos="0  0.20 0.200" mass="0.020" rgba=".1 .1 .1 1"/>
      <geom name="servo2" type="box" size="0.006 0.0118 0.0125" pos="0 -0.20 0.200" mass="0.020" rgba=".1 .1 .1 1"/>

      <!-- Landing gear: 4 feet at the tail, y = +-0.40 (outboard of the elevons, wide against
           roll-over: tip angle atan(0.40/0.34) = 50 deg) and x = +-0.12 (the narrow direction
           of a flying wing: tip angle atan(0.12/0.34) = 19 deg). Feet bottom at z = 0.34,
           5 cm below the elevons' trailing edge (paper: the gear "cannot be very high"; this
           gap is what degrades CEA near the ground). 0.060 kg total (estimate): 5 g per
           rubber foot, 10 g per carbon strut. Struts leave the wing at z = 0.19. -->
      <geom name="gear1" class="landing_gear" pos=" 0.12  0.40 0.328" mass="0.005"/>
      <geom name="gear2" class="landing_gear" pos="-0.12  0.40 0.328" mass="0.005"/>
      <geom name="gear3" class="landing_gear" pos="-0.12 -0.40 0.328" mass="0.005"/>
      <geom name="gear4" class="landing_gear" pos=" 0.12 -0.40 0.328" mass="0.005"/>
      <geom name="gear1_strut" class="gear_strut" fromto="0  0.40 0.19  0.12  0.40 0.328" mass="0.010"/>
      <geom name="gear2_strut" class="gear_strut" fromto="0  0.40 0.19 -0.12  0.40 0.328" mass="0.010"/>
      <geom name="gear3_strut" class="gear_strut" fromto="0 -0.40 0.19 -0.12 -0.40 0.328" mass="0.010"/>
      <geom name="gear4_strut" class="gear_strut" fromto="0 -0.40 0.19  0.12 -0.40 0.328" mass="0.010"/>

      <!-- Chase camera: trackcom keeps the qpos0 world offset from the aircraft's centre of
           mass, world-fixed orientation. Written in body coordinates of the standing pose:
           body (-2, 0, -1) = world offset (-2, 0, +1): 2 m behind (-x, the multirotor-mode
           "forward" being +x) and 1 m above, looking at the aircraft. -->
      <camera name="chase" mode="trackcom" pos="-2 0 -1" xyaxes="0 1 0 0.447 0 -0.894" fovy="50"/>

      <!-- Rotor 1: +y (paper eq. 1: tau_x = -L T1 + L T2), CCW about its thrust (hub z =
           body -z). L = 0.26 m (estimate): prop radius 0.19 m + 3.5 cm tip clearance to the
           fuselage pod's side + the pod's 3.5 cm half width (0.19 + 0.035 + 0.035).
           Hub quat (0 1 0 0): hub x = body x, hub y = body -y, hub z = body -z.
           Disc plane 4.5 cm in front of the wing leading edge: 3.7 cm clearance after the
           0.5 cm blade-tip excursion at a hinge stop and the blade's 3 mm half thickness.
           Written out exactly like rotor1 in test_stand.xml (tests/model_test.cpp). -->
      <body name="rotor1_hub" pos="0 0.26 -0.035" quat="0 1 0 0" childclass="rotor">
        <joint name="rotor1_spin" class="rotor_spin" axis="0 0 1"/>
        <geom name="rotor1_hub_geom" class="rotor_hub"/>
        <body name="rotor1_blade1" pos="0.018 0 0">
          <joint name="rotor1_blade1_hinge" class="blade1_hinge"/>
          <geom class="blade_grip"/><geom class="blade_root"/><geom class="blade_tip"/>
        </body>
        <body name="rotor1_blade2" pos="-0.018 0 0" quat="0 0 0 1">
          <joint name="rotor1_blade2_hinge" class="blade2_hinge"/>
          <geom class="blade_grip"/><geom class="blade_root"/><geom class="blade_tip"/>
        </body>
      </body>

      <!-- Rotor 2: -y, counter-rotating (spin axis 0 0 -1 = CW about its thrust). The same
           bodies and hinge classes as rotor 1: reflecting rotor 1 through its hub x-z plane
           leaves both hinge lines (in the blade x-z planes) where they are and reverses the
           spin, so this block IS rotor 1's mirror image with only the spin axis sign changed.
           Checked: lagging raises blade 1's pitch and lowers blade 2's on both rotors; the
           hinge joint ANGLE of a given physical lag has the opposite sign on rotor 2 (a
           mirrored hinge angle), e.g. +0.2 rad on rotor1_blade1 = 0.14 rad lag, on
           rotor2_blade1 = 0.14 rad lead. -->
      <body name="rotor2_hub" pos="0 -0.26 -0.035" quat="0 1 0 0" childclass="rotor">
        <joint name="rotor2_spin" class="rotor_spin" axis="0 0 -1"/>
        <geom name="rotor2_hub_geom" class="rotor_hub"/>
        <body name="rotor2_blade1" pos="0.018 0 0">
          <joint name="rotor2_blade1_hinge" class="blade1_hinge"/>
          <geom class="blade_grip"/><geom class="blade_root"/><geom class="blade_tip"/>
        </body>
        <body name="rotor2_blade2" pos="-0.018 0 0" quat="0 0 0 1">
          <joint name="rotor2_blade2_hinge" class="blade2_hinge"/>
          <geom class="blade_grip"/><geom class="blade_root"/><geom class="blade_tip"/>
        </body>
      </body>

      <!-- Elevons: hinged at the main-wing trailing edge (z = 0.23), behind each rotor in its
           slipstream. Span 0.20 m (estimate: the contracted slipstream, ~0.7 R = 0.13 m
           radius, minus the weak hub core) centred on the rotor (y = 0.16..0.36), chord
           0.06 m (estimate, ~27 % of the wing chord), 3D-printed/balsa 0.015 kg each
           (estimate). Hinge axis +y for both: a POSITIVE hinge angle moves the trailing edge
           towards +x on both sides (rotation about +y takes +z to +x). Range +-30 deg. -->
      <body name="elevon1" pos="0 0.26 0.23">
        <joint name="elevon1_hinge" class="elevon_hinge"/>
        <geom name="elevon1_geom" type="box" size="0.004 0.10 0.03" pos="0 0 0.03" mass="0.015" rgba=".95 .55 .15 1"/>
      </body>
      <body name="elevon2" pos="0 -0.26 0.23">
        <joint name="elevon2_hinge" class="elevon_hinge"/>
        <geom name="elevon2_geom" type="box" size="0.004 0.10 0.03" pos="0 0 0.03" mass="0.015" rgba=".95 .55 .15 1"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <!-- Disabled weld of the airframe to the world, for benchmarks and equivalence tests.
         MuJoCo 2.2.2 takes its relative pose from qpos0 (the standing pose): to hold the
         aircraft elsewhere, write eq_data[3..5] (world origin in body frame) and
         eq_data[6..9] (world-to-body quat) of weld "hold" before setting m->eq_active
         (2.2.2 keeps eq_active in mjModel, not mjData). -->
    <weld name="hold" body1="airframe" active="false"/>
  </equality>

  <actuator>
    <!-- ctrl = shaft torque, N m (motor_esc effect), about the spin joint's own axis: positive
         ctrl accelerates either rotor in its nominal direction (rotor2's axis is 0 0 -1). -->
    <motor name="rotor1_motor" class="rotor_motor" joint="rotor1_spin"/>
    <motor name="rotor2_motor" class="rotor_motor" joint="rotor2_spin"/>
    <!-- KST DS215MG servos. ctrlrange in RADIANS: MuJoCo 2.2.2's compiler angle="degree"
         converts joint ranges but not actuator ctrlrange (checked: the compiled model keeps
         -0.5236 0.5236). kp 5 N m/rad (estimate: ~0.5 N m stall torque reached at ~6 deg
         error). Rate limit, deadband and the 50 Hz PWM belong to the servo effect. -->
    <position name="elevon1_servo" joint="elevon1_hinge" kp="5" ctrllimited="true" ctrlrange="-0.5236 0.5236"/>
    <position name="elevon2_servo" joint="elevon2_hinge" kp="5" ctrllimited="true" ctrlrange="-0.5236 0.5236"/>
  </actuator>

  <sensor>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <jointpos name="rotor1_angle" joint="rotor1_spin"/>
    <jointvel name="rotor1_speed" joint="rotor1_spin"/>
    <jointpos name="rotor2_angle" joint="rotor2_spin"/>
    <jointvel name="rotor2_speed" joint="rotor2_spin"/>
    <jointpos name="rotor1_blade1_hinge_angle" joint="rotor1_blade1_hinge"/>
    <jointpos name="rotor1_blade2_hinge_angle" joint="rotor1_blade2_hinge"/>
    <jointpos name="rotor2_blade1_hinge_angle" joint="rotor2_blade1_hinge"/>
    <jointpos name="rotor2_blade2_hinge_angle" joint="rotor2_blade2_hinge"/>
    <jointpos name="elevon1_angle" joint="elevon1_hinge"/>
    <jointpos name="elevon2_angle" joint="elevon2_hinge"/>
  </sensor>

  <custom>
    <!-- ================= com_offset: residual balance error (physics/com_offset.h) =========
         The geoms put the centre of mass on the body origin, the battery being the trim. The
         real aircraft is balanced by sliding the 0.40 kg pack on its strap and checking by
         hand; estimate of what remains along body x (normal to the wing, the pitch lever):
         strap position +-5 mm (pack 18 % of the mass: +-0.9 mm), LiDAR/computer mounting and
         cable routing +-1 mm, foam-wing thickness asymmetry +-0.5 mm: 1.4 mm RSS, 2 mm taken
         (~1.5 sigma; 0.044 N m of gravity moment in hover, 7 % of the elevons' 0.67 N m).
         Sign (-x, towards the computer's face) chosen so that the pitch error of a ground
         take-off has the sign of the paper's Fig. 7; the magnitude is not fitted. The flight
         controller does not know it: its integrators trim it in flight. -->
    <numeric name="com_offset.enabled" data="1"/>
    <numeric name="com_offset.offset_B_m" data="-0.002 0 0"/>
    <!-- ================= mass_error: payload the model lacks (physics/mass_error.h) ========
         A point mass at the aircraft's centre of mass; the flight software keeps the nominal
         mass. Range 0 .. 1 kg: a second battery, a heavier sensor than the 0.5 kg LiDAR,
         mounts and cabling added after weighing; estimate. 0 = off. -->
    <numeric name="mass_error.delta_kg" data="0"/>
  </custom>

  <keyframe>
    <!-- qpos: airframe_free (7), rotor1_spin, rotor1_blade1/2_hinge, rotor2_spin,
         rotor2_blade1/2_hinge, elevon1_hinge, elevon2_hinge. -->
    <!-- Standing on the gear at the take-off spot (= qpos0). -->
    <key name="ground" qpos="0 0 0.34  0 1 0 0  0 0 0  0 0 0  0 0"/>
    <!-- Standing on the pedestal (pedestal.xml: top at 0.30 m, centre x = 3 m). -->
    <key name="pedestal" qpos="3 0 0.64  0 1 0 0  0 0 0  0 0 0  0 0"/>
  </keyframe>
</mujoco>
