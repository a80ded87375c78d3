<mujoco>
  <!-- Airframe aerodynamics of Hong He (src/physics/wing_aero.*, propwash.*,
       elevon_ground_effect.h, ground_pitch_disturbance.*; docs/aerodynamics.md).
       Included once by hong_he.xml. Body frame as in hong_he.xml: x normal to the wing, y span,
       z towards the tail. Geometry here must match the airframe geoms (checked at load). -->
  <custom>
    <!-- ================= wing_aero: strip theory ================= -->
    <numeric name="wing_aero.enabled" data="1"/>
    <!-- Strip evaluation rate: 1 kHz = every 10th physics step at dt 1e-4, forces held between,
         the rate of the mixer and rate loop that act on them. The airframe's aerodynamic time
         scales (chord/speed >= 20 ms, servo slews 20-40 ms, slipstream following the Pitt-Peters
         inflow, time constant ~ 10 ms) are >= 10 updates. It is 6-7 % of the step cost at
         2 kHz. tests/physics_wing_aero_test.cpp checks it against evaluating every step. -->
    <numeric name="wing_aero.update_hz" data="1000"/>
    <!-- Flap carry-over: angle-of-attack shift per radian of elevon deflection on the wing
         strips ahead of an elevon (times their span overlap). Thin-airfoil (Glauert) plain-flap
         effectiveness for cf/c = 0.06/0.28 = 0.21: tau = 1 - (theta_f - sin theta_f)/pi = 0.57,
         times the empirical plain-flap correction ~0.8 (DATCOM/Raymer class, moderate
         deflections, t/c ~ 0.1) = 0.45 over the whole 0.28 m section. The elevon's own strips
         carry 0.06/0.28 of the section's angle change; the wing's 0.22 m chord the rest:
         (0.45 * 0.28 - 0.06) / 0.22 = 0.30. -->
    <numeric name="wing_aero.flap_carryover" data="0.30"/>
    <!-- Section load (session 3): the elevon is the aft 21 % of the wing-plus-elevon section, not
         a plate of its own. Of the lift from the section's angle of attack it carries the
         thin-airfoil share (4.5 % of the section's on 21 % of its chord: 0.21 of the mean load
         per unit chord), moving to a plate's even load after stall; the wing strips ahead carry
         the rest over that part of the flap chord (physics/flap_load_share.h). The elevon's own
         deflection keeps its load (K_e unchanged). 0: the elevon strips as independent plates
         at the full local angle of attack, as until session 2: with the slipstream's cross flow
         that put a third of the immersed section's normal force on the elevons, 0.25 m behind
         the centre of mass (-0.69 of the -1.11 N m nose-down moment at -58 deg / 7 m/s). -->
    <numeric name="wing_aero.flap_section_load" data="1"/>

    <!-- Main wing: span 1.07 m (paper Table I), chord 0.22 m, leading edge at body z 0.01
         (hong_he.xml geom main_wing, estimates from the photos). 24 strips of 4.5 cm: ~6
         across each slipstream (diameter ~0.3 m at the wing). Aspect ratio b/c = 4.86.
         Oswald e 0.85: rectangular planform (0.8-0.9). -->
    <numeric name="wing_aero.wing.span" data="1.07"/>
    <numeric name="wing_aero.wing.chord" data="0.22"/>
    <numeric name="wing_aero.wing.x" data="0"/>
    <numeric name="wing_aero.wing.le_z" data="0.01"/>
    <numeric name="wing_aero.wing.strips" data="24"/>
    <numeric name="wing_aero.wing.aspect_ratio" data="4.86"/>
    <numeric name="wing_aero.wing.oswald" data="0.85"/>
    <!-- Section: symmetric ~11 % foam section (estimate: a tail-sitter that hovers in its own
         slipstream is usually built symmetric so hover needs no trim), Re ~ 1.5e5 at
         cruise (9 m/s x 0.22 m). Lift slope 0.9 x 2 pi (low-Re loss vs thin-airfoil 2 pi);
         stall 14 deg on the finite wing (NACA 0012-class 2-D stall ~12-13 deg at Re 1.6e5, a
         little later on an AR 4.9 wing); cd0 0.02 and cd2 0.7/rad^2 (NACA 0012-class low-Re
         drag: 0.011 at 0 deg rising to ~0.025 at 8 deg, plus surface finish); post-stall
         flat-plate normal force 1.2 (Hoerner, Fluid-Dynamic Drag: rectangular plates of
         AR ~5; the 2-D value 1.98 applies only to infinite plates). -->
    <numeric name="wing_aero.wing.cl0" data="0"/>
    <numeric name="wing_aero.wing.cl_alpha" data="5.7"/>
    <numeric name="wing_aero.wing.alpha_stall_deg" data="14"/>
    <numeric name="wing_aero.wing.stall_width_deg" data="3"/>
    <numeric name="wing_aero.wing.cd0" data="0.02"/>
    <numeric name="wing_aero.wing.cd2" data="0.7"/>
    <numeric name="wing_aero.wing.cd90" data="1.2"/>
    <!-- Post-stall branch (each surface has one): 0 flat plate, normal force cd90 sin alpha
         (PX4 SIH, Khan & Nahon); 1 Viterna & Corrigan (1982, NASA CP-2230), the wind-turbine
         extrapolation (AirfoilPrep, AeroDyn) whose lift keeps a plateau after stall: the wing
         at 25 deg C_L 0.80 against the plate's 0.46. Plate by default (what sessions 1-3 were
         built and tuned on); Viterna's consequences, measured: docs/aerodynamics.md. -->
    <numeric name="wing_aero.wing.post_stall" data="0"/>

    <!-- Canard: span 0.50 m, chord 0.10 m, leading edge at z -0.175 (hong_he.xml geom
         canard, estimates), upstream of the rotor discs: it sees the rotors' inflow. 10 strips
         of 5 cm. AR 5. Section as the wing but smaller Re (~6e4): slope 5.5/rad, stall 12 deg,
         cd0 0.025, cd2 0.8 (low-Re sections, Selig/UIUC data class). -->
    <numeric name="wing_aero.canard.span" data="0.5"/>
    <numeric name="wing_aero.canard.chord" data="0.1"/>
    <numeric name="wing_aero.canard.x" data="0"/>
    <numeric name="wing_aero.canard.le_z" data="-0.175"/>
    <numeric name="wing_aero.canard.strips" data="10"/>
    <numeric name="wing_aero.canard.aspect_ratio" data="5.0"/>
    <numeric name="wing_aero.canard.oswald" data="0.85"/>
    <numeric name="wing_aero.canard.cl0" data="0"/>
    <numeric name="wing_aero.canard.cl_alpha" data="5.5"/>
    <numeric name="wing_aero.canard.alpha_stall_deg" data="12"/>
    <numeric name="wing_aero.canard.stall_width_deg" data="3"/>
    <numeric name="wing_aero.canard.cd0" data="0.025"/>
    <numeric name="wing_aero.canard.cd2" data="0.8"/>
    <numeric name="wing_aero.canard.cd90" data="1.2"/>
    <numeric name="wing_aero.canard.post_stall" data="0"/>

    <!-- Elevons (each): span 0.20 m, chord 0.06 m from the hinge (hong_he.xml bodies
         elevon1/2, estimates), 4 strips of 5 cm on the elevon body. They are the main wing's
         trailing-edge flaps, so their finite-span correction uses the wing's aspect ratio.
         Section: lift slope as the wing. A plain flap loses lift effectiveness gradually, not
         by a sudden stall (DATCOM plain-flap correction K': ~1 up to 10 deg, ~0.8 at 20 deg,
         ~0.6 at 30 deg): the elevon's own strips stall progressively from ~22 deg (stall 25,
         blend 5) while the carry-over stays linear, so the section's flap lift at 30 deg is
         ~0.7 of linear. cd0 0.03 (hinge gap and blunt 8 mm trailing edge); cd2 0.8; flat
         plate 1.2. -->
    <numeric name="wing_aero.elevon.span" data="0.2"/>
    <numeric name="wing_aero.elevon.chord" data="0.06"/>
    <numeric name="wing_aero.elevon.strips" data="4"/>
    <numeric name="wing_aero.elevon.aspect_ratio" data="4.86"/>
    <numeric name="wing_aero.elevon.oswald" data="0.85"/>
    <numeric name="wing_aero.elevon.cl0" data="0"/>
    <numeric name="wing_aero.elevon.cl_alpha" data="5.7"/>
    <numeric name="wing_aero.elevon.alpha_stall_deg" data="25"/>
    <numeric name="wing_aero.elevon.stall_width_deg" data="5"/>
    <numeric name="wing_aero.elevon.cd0" data="0.03"/>
    <numeric name="wing_aero.elevon.cd2" data="0.8"/>
    <numeric name="wing_aero.elevon.cd90" data="1.2"/>
    <!-- Plate: the DATCOM plain-flap loss above is set with it (a Viterna plateau would
         contradict it). -->
    <numeric name="wing_aero.elevon.post_stall" data="0"/>

    <!-- ================= propwash: momentum-theory slipstream ================= -->
    <numeric name="propwash.enabled" data="1"/>
    <!-- 1: dv(s) = v_i (1 + s/sqrt(R^2 + s^2)), radius by continuity (the surfaces sit 0.24 R
         to 1.7 R behind the disc, where the slipstream is still developing); 2: fully
         contracted 2 v_i at R/sqrt2 from the disc on (PX4 SIH), for comparison. -->
    <numeric name="propwash.contraction_model" data="1"/>
    <!-- Slipstream edge: mixing layer of width 0.1 R at the disc (tip-vortex core, estimate)
         growing at 0.18 per unit length (vorticity thickness of a single-stream mixing layer,
         Brown & Roshko 1974): ~7 cm at the elevons. -->
    <numeric name="propwash.edge_width_ratio" data="0.1"/>
    <numeric name="propwash.edge_growth" data="0.18"/>
    <!-- Swirl: uniform across the slipstream (blade circulation ~ r), v_theta = 3Q/(2 pi rho
         (V + v_i) R^3) ~ 2 m/s at hover, times 0.3: the swirl's load on the wing changes sign
         across the slipstream axis, so its lifting-surface response is that of ~AR 0.7 lobes,
         ~0.3 of the strips' AR-4.9 lift slope (Helmbold: 1.1-1.5/rad vs 4.0/rad). Linear inside
         0.2 r(s): the blades start at 0.035 m = 0.18 R (blade_element.root_radius) behind a
         16 mm hub. Wing and canard strips only (the elevons see the wing-straightened flow). -->
    <numeric name="propwash.swirl" data="0.3"/>
    <numeric name="propwash.swirl_core_ratio" data="0.2"/>
    <!-- Wake skew by the cross flow in the wing plane (1 = convected with the mean slipstream
         speed V + 1.5 v_i). -->
    <numeric name="propwash.wake_skew" data="1"/>
    <!-- Inflow ahead of the disc (canard) applied up to 1.5 R upstream (faded from 0.75 R):
         the law gives 0.4 v_i at 0.75 R and 0.17 v_i at 1.5 R. -->
    <numeric name="propwash.upstream_extent" data="1.5"/>
    <!-- Jet-boundary relief: a wing panel immersed in a round slipstream whose diameter is
         comparable to its chord carries well under the strip (2-D) lift for a flow angle
         inside the slipstream (cross flow, the vehicle's own motion), since the pressure is
         relieved at the jet boundary (Koning 1935; Rethorst 1958 jet-wing theory; Jameson,
         NASA CR-1632, 1970). Estimate: Helmbold lift slope of the immersed panel, AR = slipstream
         width / chord ~ 0.30/0.22 = 1.4: 2.0/rad against the strips' 4.0/rad: 0.5. Applied to
         the flow angle's share only (cl = eta cl(a + shift) + (1 - eta) cl(shift)), so the
         elevons' flap carry-over and K_e keep their calibration (the same relief would lower
         them as well: an open question). Wing and canard strips, immersed part. -->
    <numeric name="propwash.jet_lift_factor" data="0.5"/>

    <!-- ================= body_aero: the pod and the landing gear ================= -->
    <!-- Cross-flow principle (src/physics/body_aero.h; Allen & Perkins 1951, NACA TR 1048;
         Jorgensen 1977, NASA TR R-474). Until session 6 these bodies had no aerodynamics. -->
    <numeric name="body_aero.enabled" data="1"/>
    <!-- As wing_aero: every 10th physics step, the wrench held between. -->
    <numeric name="body_aero.update_hz" data="1000"/>
    <numeric name="body_aero.segment_length" data="0.05"/>
    <!-- Pod: the LiDAR box in the nose, then the fuselage box, along body z (nose at z -0.271).
         Its free length ends at the main wing's leading edge (z 0.01): from there the wing's
         strips, which run through the pod's 7 cm, carry the section (wing-body carry-over). -->
    <text name="body_aero.pod.geoms" data="lidar fuselage"/>
    <numeric name="body_aero.pod.length" data="0.281"/>
    <!-- eta C_dc: rounded-rectangle section (3-D printed, corner radius ~0.1 of the width),
         subcritical (cross flow 4 m/s x 7 cm: Re 2e4): C_dc ~1.5 between the sharp square's 2.0
         and the r/b 0.17 section's 1.2 (Hoerner, Fluid-Dynamic Drag, ch. 3); finite length
         eta 0.63 (Allen & Perkins: L/d 4-8, one free end). -->
    <numeric name="body_aero.pod.cd_crossflow" data="0.95"/>
    <!-- Added mass of a square section in cross flow, 1.51 rho pi a^2 (a = half width across
         the flow; Patton 1965, as tabulated in DNV-RP-C205 Table A-1). -->
    <numeric name="body_aero.pod.added_mass" data="1.51"/>
    <!-- The LiDAR's flat front face, sharp edged, followed by the pod: forebody drag 0.8 of its
         area (Hoerner, flat-faced cylinders). -->
    <numeric name="body_aero.pod.cd_nose" data="0.8"/>
    <!-- Gear: four 10 mm carbon struts (Re 6e3 at 9 m/s: circular cylinder C_d 1.2, times eta
         ~0.85 for L/d 18 with one end at the wing: 1.0) and four 24 mm rubber feet (sphere,
         subcritical, 0.47). -->
    <text name="body_aero.gear.geoms" data="gear1_strut gear2_strut gear3_strut gear4_strut gear1 gear2 gear3 gear4"/>
    <numeric name="body_aero.gear.cd_crossflow" data="1.0"/>
    <numeric name="body_aero.gear.cd_sphere" data="0.47"/>

    <!-- ================= elevon_ground_effect ================= -->
    <!-- k(h) = 1 - k + k <min(1, h/h0)^2>, < > = the average over the elevon chord (trailing edge
         to hinge), h = height above the floor/pedestal along the slipstream in prop diameters,
         D = 0.38 m (src/physics/elevon_ground_effect.h). Paper SI/SIV-A (after Baker et al.
         1970): near the ground the elevons' moment "decreased or even disappeared"; on a
         lifted pedestal it came back. The floor stops the axial flow (k = 1: no penetration);
         within the impingement (deflection) zone the axial velocity falls about linearly to
         the wall (stagnation-point flow). Zone thickness: about one to 1.2 jet diameters above
         the wall (Beltaos & Rajaratnam 1974; Giralt, Chia & Trass 1977); the slipstream is
         ~0.28 m = 0.74 D wide at the elevons, so h0 = 1.2 x 0.74 D = 0.87 D (0.33 m; the rotor
         disc itself is only ~1 D above the floor, so the whole slipstream below it is turning).
         The zone height is session 2's estimate, where it set the 5 % point of an exponential
         law (1 - 0.9 exp(-(h/D)/0.29)). Result: standing (trailing edge 0.05 m, hinge 0.11 m
         above the floor) 0.06; on the 0.30 m pedestal with an open top, or in flight, 1. -->
    <numeric name="elevon_ground_effect.enabled" data="1"/>
    <numeric name="elevon_ground_effect.k" data="1.0"/>
    <numeric name="elevon_ground_effect.h0" data="0.87"/>

    <!-- ================= ground_pitch_disturbance ================= -->
    <!-- tau_y = T D (moment_coeff + stiffness_coeff theta) exp(-(h/D)/h0). Order-of-magnitude
         estimate, on since session 2: near the floor twin-jet VTOLs feel wall-jet suck-down
         and fountain loads of a few % of the thrust (Kuhn 1959, NASA Memo 1-4-59L); on Hong He
         the fountain between the rotors rises against a pod whose faces differ (battery on +x,
         computer on -x). 1 % T D (0.08 N m at hover thrust) = a 5 % T fountain load 7.6 cm off
         the centre of mass, or the whole thrust reaction shifted 4 mm. Stiffness sign unknown,
         0. Decays over the impingement zone like the elevon loss (e-folding 0.29 D: 4 % left
         at h/D 0.92); gone on the pedestal.
         Without it the CEA take-off pitch error is 10x the pedestal case and 12x SEA's (with
         it 25x and 14x): docs/flight.md, take-off. -->
    <numeric name="ground_pitch_disturbance.enabled" data="1"/>
    <numeric name="ground_pitch_disturbance.moment_coeff" data="0.01"/>
    <numeric name="ground_pitch_disturbance.stiffness_coeff" data="0"/>
    <numeric name="ground_pitch_disturbance.h0" data="0.29"/>
  </custom>
</mujoco>
