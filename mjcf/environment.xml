<mujoco>
  <!-- Shared by every hongsim model: the air and the physics options all models use.
       MuJoCo's own fluid model stays off (option density/viscosity 0): hongsim's
       aerodynamic effects compute every air force. -->
  <option timestep="0.0001" integrator="Euler" density="0" viscosity="0" gravity="0 0 -9.81">
    <!-- Euler with hongsim's mj_step1/mj_step2 split: the effects add their forces between
         the two halves. The timestep comes from the dt convergence study (hongsim stand). -->
  </option>
  <custom>
    <!-- ISA sea-level air; the paper's lab in Hong Kong is at sea level. -->
    <numeric name="air.density" data="1.225"/>
    <!-- Constant wind everywhere (world frame, m/s), added to the scenario's fans and gusts
         (sim/steady_wind.h). Range +-10 m/s: above what the airframe can hover in (the
         paper's fans give 4.5 m/s); 0 0 0 = still lab air. -->
    <numeric name="wind.steady_m_s" data="0 0 0"/>
  </custom>
</mujoco>
