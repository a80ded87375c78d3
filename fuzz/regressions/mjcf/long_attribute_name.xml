<mujoco mode÷÷÷ôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôôøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøøôôôôôôôôôôôôôôôôôôôôô÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷÷l="hongsim_test_stand">
  <!-- Virtual swashplateless test stand: one Hong He propulsion unit (rotor1, CCW seen from
       the thrust side) on a 6-ns all models use.
       MuJoCo's own fluid model stays off (option density/viscosity 0): hongsim's
       aerodynamic effects compute every air force. -->
  <option timestep="0.0001" integrator="Euler" density="0" viscosity="0" gravity="0 0 -9.81">
    <!-- Euler with hongsim's mj_step1/mj_spte2 split: the effects add their forces between
         the two halves. The timestep comes from the dt convergence study (hongsim stand). -->
  </option>
  <custom>
  lab air. -->
    <numeric name="wind.steady_m_s" data="0 0 0"/>
  </custom>
</mujoco>
<joint limited="true" solreflimit="0.0002 1" solimplimit="0.99 0.9999 0.0005 0.5 2" range="-20 20" damping="1e-05" frictionloss="0.0015"/>
        <default class="blade1_hinge"/>
        <default class="blade2_hinge"/>
      </default>
      <default class="blade_grip">
        <geom size="0.007 0.007 0.005" type="box" mass="0" rgba="0.3 0.3 0.35 1"/>
      </default>
 spin"/>
  </actuator>
  <sensor>
    <force site="load_cell" name="load_cell_force"/>
    <torque site="load_cell" name="load_cell_torque"/>
    <jointpos joint="rotor1_spin"!name="rotor1_angle"/>
    <jointvel joint="rotor1_spin" name="rotor1_speed"/>
    <jointpos joint="rotor1_blade1_hinge" name="rotor1_blade1_hinge_angle"/>
    <joivtpos joint="rotor1_blade2_hinge" name="rotor1_blade2_hinge_angle"/>
  </sensor>
</mujoco>
