<mujoco model="hongsim_test_stand">
  <!-- Virtual swashplateless test stand: one Hong He propulsion unit (rotor1, CCW seen from
       the thrust side) on a 6-axis load cell, thrust up, 1 m above the floor (rotor ground
       effect < 0.3 %). Same rotor definition as hong_he.xml (rotor.xml). -->
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0001"/>
  <size njmax="500" nconmax="100" nuserdata="64"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <default class="main">
    <default class="rotor">
      <geom contype="0" conaffinity="0" group="1" rgba="0.55 0.55 0.6 1"/>
      <default class="rotor_spin">
        <joint limited="false" armature="3.7e-05"/>
      </default>
      <default class="rotor_hub">
        <geom size="0.016 0.009 0" type="cylinder" mass="0"/>
      </default>
      <default class="blade_hinge">
        <joint limited="true" solreflimit="0.0002 1" solimplimit="0.99 0.9999 0.0005 0.5 2" range="-20 20" damping="1e-05" frictionloss="0.0015"/>
        <default class="blade1_hinge"/>
        <default class="blade2_hinge"/>
      </default>
      <default class="blade_grip">
        <geom size="0.007 0.007 0.005" type="box" mass="0" rgba="0.3 0.3 0.35 1"/>
      </default>
      <default class="blade_root">
        <geom size="0.028 0.016 0.003" type="box" mass="0" rgba="0.12 0.12 0.12 1"/>
      </default>
      <default class="blade_tip">
        <geom size="0.051 0.012 0.0015" type="box" mass="0" rgba="0.12 0.12 0.12 1"/>
      </default>
    </default>
    <default class="rotor_motor">
      <general ctrllimited="false"/>
    </default>
  </default>
  <custom>
    <numeric name="air.density" size="1" data="1.225"/>
    <numeric name="wind.steady_m_s" size="3" data="0 0 0"/>
    <numeric name="blade_element.enabled" size="1" data="1"/>
    <numeric name="blade_element.n_elements" size="1" data="10"/>
    <numeric name="blade_element.tip_radius" size="1" data="0.19"/>
    <numeric name="blade_element.root_radius" size="1" data="0.035"/>
    <numeric name="blade_element.chord_root" size="1" data="0.032"/>
    <numeric name="blade_element.chord_tip" size="1" data="0.016"/>
    <numeric name="blade_element.geometric_pitch" size="1" data="0.127"/>
    <numeric name="blade_element.collective_offset_deg" size="1" data="0"/>
    <numeric name="blade_element.cl0" size="1" data="0.35"/>
    <numeric name="blade_element.cl_alpha" size="1" data="5.3"/>
    <numeric name="blade_element.alpha_stall_deg" size="1" data="12"/>
    <numeric name="blade_element.stall_width_deg" size="1" data="3"/>
    <numeric name="blade_element.cd0" size="1" data="0.03"/>
    <numeric name="blade_element.cd2" size="1" data="1.6"/>
    <numeric name="blade_element.cd90" size="1" data="1.8"/>
    <numeric name="blade_element.tip_loss" size="1" data="1"/>
    <numeric name="induced_inflow.enabled" size="1" data="1"/>
    <numeric name="induced_inflow.model" size="1" data="2"/>
    <numeric name="rotor_ground_effect.enabled" size="1" data="1"/>
    <numeric name="rotor_ground_effect.min_height_ratio" size="1" data="0.5"/>
    <numeric name="motor_esc.enabled" size="1" data="1"/>
    <numeric name="motor_esc.kv_rpm_per_v" size="1" data="450"/>
    <numeric name="motor_esc.resistance_ohm" size="1" data="0.16"/>
    <numeric name="motor_esc.inductance_h" size="1" data="4e-05"/>
    <numeric name="motor_esc.no_load_current_a" size="1" data="0.5"/>
    <numeric name="motor_esc.current_limit_a" size="1" data="45"/>
    <numeric name="motor_esc.latency_s" size="1" data="5e-05"/>
    <numeric name="encoder.rate_hz" size="1" data="910"/>
    <numeric name="encoder.bits" size="1" data="12"/>
    <numeric name="encoder.offset_residual_deg" size="1" data="0.5"/>
    <numeric name="encoder.pwm_latency" size="1" data="1"/>
    <numeric name="encoder.filter_delay_s" size="1" data="0"/>
    <numeric name="blade_hinge.frictionloss_nm" size="1" data="0.0015"/>
    <numeric name="blade_mass_imbalance.delta_kg" size="1" data="0"/>
    <numeric name="rotor_thrust_loss.fraction" size="2" data="0 0"/>
    <numeric name="battery.enabled" size="1" data="1"/>
    <numeric name="battery.cells" size="1" data="6"/>
    <numeric name="battery.capacity_ah" size="1" data="2.6"/>
    <numeric name="battery.internal_resistance_ohm" size="1" data="0.04"/>
    <numeric name="battery.initial_soc" size="1" data="0.85"/>
    <numeric name="battery.ocv_soc" size="12" data="0 0.05 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1"/>
    <numeric name="esc_lag.tau_s" size="1" data="0"/>
    <numeric name="battery.ocv_cell_v" size="12" data="3.27 3.61 3.69 3.73 3.77 3.79 3.82 3.87 3.92 4 4.08 4.2"/>
  </custom>
  <worldbody>
    <geom name="floor" size="2 2 0.1" type="plane" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1"/>
    <light pos="0 -1 3" dir="0 0.287348 -0.957826" diffuse="0.8 0.8 0.8"/>
    <body name="stand_mount" pos="0 0 1">
      <geom name="stand_column" size="0.02 0.49" pos="0 0 -0.51" quat="0 1 0 0" type="cylinder" contype="0" conaffinity="0" mass="2" rgba="0.3 0.3 0.3 1"/>
      <geom name="motor1_stator" size="0.028 0.012" pos="0 0 0.012" type="cylinder" contype="0" conaffinity="0" mass="0.163" rgba="0.2 0.2 0.25 1"/>
      <site name="load_cell" pos="0 0 0" size="0.01"/>
      <body name="rotor1_hub" childclass="rotor" pos="0 0 0.035">
        <joint name="rotor1_spin" class="rotor_spin" pos="0 0 0" axis="0 0 1"/>
        <geom name="rotor1_hub_geom" class="rotor_hub" mass="0.03"/>
        <body name="rotor1_blade1" pos="0.018 0 0">
          <joint name="rotor1_blade1_hinge" class="blade1_hinge" pos="0 0 0" axis="0.707107 0 -0.707107" range="-0.349066 0.349066"/>
          <geom class="blade_grip" pos="0.007 0 0" mass="0.006"/>
          <geom class="blade_root" pos="0.042 0 0" mass="0.0065"/>
          <geom class="blade_tip" pos="0.121 0 0" mass="0.0045"/>
        </body>
        <body name="rotor1_blade2" pos="-0.018 0 0" quat="0 0 0 1">
          <joint name="rotor1_blade2_hinge" class="blade2_hinge" pos="0 0 0" axis="0.707107 0 0.707107" range="-0.349066 0.349066"/>
          <geom class="blade_grip" pos="0.007 0 0" mass="0.006"/>
          <geom class="blade_root" pos="0.042 0 0" mass="0.0065"/>
          <geom class="blade_tip" pos="0.121 0 0" mass="0.0045"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="rotor1_motor" class="rotor_motor" joint="rotor1_spin"/>
  </actuator>
  <sensor>
    <force site="load_cell" name="load_cell_force"/>
    <torque site="load_cell" name="load_cell_torque"/>
    <jointpos joint="rotor1_spin" name="rotor1_angle"/>
    <jointvel joint="rotor1_spin" name="rotor1_speed"/>
    <jointpos joint="rotor1_blade1_hinge" name="rotor1_blade1_hinge_angle"/>
    <jointpos joint="rotor1_blade2_hinge" name="rotor1_blade2_hinge_angle"/>
  </sensor>
</mujoco>
