<mujoco>
  <custom>
    <!-- Mixer plugin configuration (plugins/sea, plugins/cea): the constants of the paper's
         eq. (2)-(3) as a flight controller would be configured. Each plugin takes the keys it
         declares; a scenario's `mixer:` section overrides them. -->
    <!-- Thrust model near hover, T = K_t (C - C0) per rotor: tangent of the stand's thrust
         vs throttle curve at hover (hongsim stand: 11.0 N at C = 0.560, T ~ C^2). -->
    <numeric name="mixer.K_t" data="39.3"/>
    <numeric name="mixer.C0" data="0.28"/>
    <!-- Rotor arm along body y (hong_he.xml: rotors at y = +-0.26 m). -->
    <numeric name="mixer.L" data="0.26"/>
    <!-- Swashplateless constants from `hongsim stand` at hover throttle. -->
    <numeric name="mixer.K_a" data="5.0"/>
    <numeric name="mixer.gamma0_deg" data="49.3"/>
    <!-- PULSAR caps the amplitude at 0.1 of full throttle (the stand's linear range). -->
    <numeric name="mixer.A_max" data="0.1"/>
    <numeric name="mixer.A_deadzone" data="0.002"/>
    <!-- Elevon effectiveness in hover (slipstream), N m per rad of hinge angle per elevon:
         yaw (K_e) and pitch (K_e_pitch), measured on the held aircraft at hover thrust with
         all aerodynamic effects on (docs/aerodynamics.md: 3.31 N m/rad differential yaw and
         2.20 N m/rad symmetric pitch for both elevons, linear within 2 % up to 10 deg). -->
    <numeric name="mixer.K_e" data="1.65"/>
    <numeric name="mixer.K_e_pitch" data="1.10"/>
    <numeric name="mixer.elevon_max_deg" data="30"/>
    <!-- Battery compensation as PULSAR: gains hold at V_nominal (6S at 85 % charge). -->
    <numeric name="mixer.V_nominal" data="24.0"/>
    <numeric name="mixer.battery_comp_amplitude" data="1"/>
    <numeric name="mixer.battery_comp_nominal" data="1"/>
    <numeric name="mixer.battery_comp_max" data="1.3"/>
  </custom>
</mujoco>
