<mujoco model="hongsim_test_stand">
  <!-- Virtual swashplateless test stand: one Hong He propulsion unit (rotor1, CCW seen from
       the thrust side) on a 6-axis load cell, thrust up, 1 m above the floor (rotor ground
       effect < 0.3 %). Same rotor definition as hong_he.xml (rotor.xml). -->
  <include file="environment.xml"/>
  <include file="rotor.xml"/>
  <include file="powertrain.xml"/>
  <!-- hongsim's effect state (sim/state_layout.h); the ESC's command delay line takes
       latency / dt slots: 512 holds 10 ms (the catalogue's maximum) at the dt study's 25 us. -->
  <size nuserdata="512"/>
  <compiler angle="degree" autolimits="true"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1" diffuse=".8 .8 .8"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba=".8 .8 .8 1" contype="0" conaffinity="0"/>
    <!-- The mount has no joint: it is welded to the world, so the force/torque sensors at
         its site read the full wrench the rotor and motor pass into the stand. -->
    <body name="stand_mount" pos="0 0 1.0">
      <geom name="stand_column" type="cylinder" fromto="0 0 -1 0 0 -0.02" size="0.02" mass="2" contype="0" conaffinity="0" rgba=".3 .3 .3 1"/>
      <site name="load_cell" pos="0 0 0" size="0.01"/>
      <!-- Motor stator, frame and ESC share of the MN5006 (163 g minus nothing: its bell
           inertia is the spin joint's armature; its mass sits here). -->
      <geom name="motor1_stator" type="cylinder" pos="0 0 0.012" size="0.028 0.012" mass="0.163" contype="0" conaffinity="0" rgba=".2 .2 .25 1"/>
      <body name="rotor1_hub" pos="0 0 0.035" childclass="rotor">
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
    </body>
  </worldbody>

  <actuator>
    <motor name="rotor1_motor" class="rotor_motor" joint="rotor1_spin"/>
  </actuator>

  <sensor>
    <force name="load_cell_force" site="load_cell"/>
    <torque name="load_cell_torque" site="load_cell"/>
    <jointpos name="rotor1_angle" joint="rotor1_spin"/>
    <jointvel name="rotor1_speed" joint="rotor1_spin"/>
    <jointpos name="rotor1_blade1_hinge_angle" joint="rotor1_blade1_hinge"/>
    <jointpos name="rotor1_blade2_hinge_angle" joint="rotor1_blade2_hinge"/>
  </sensor>

</mujoco>
