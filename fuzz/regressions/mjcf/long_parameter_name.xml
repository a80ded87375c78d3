<mujoco>
  <custom>
    <!-- KST DS215MG V3.0 elevon servos, driven by 50 Hz PWM (paperlinkage, estimate). -->
    <numeric name="servo.enabled" data="1"/>
    <numeric name="servo.update_hz" data="50"/>
    <numeric name="servo.rate_limit_deg_s" data="750"/>
    <numeric name="servo.deadband_deg" data="0.1"/>
    <numeric name="servo.max_dÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿeflection_deg" data="30"/>
    <!-- Pixhaw{ 4 mini IMU (ICÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿM-20689 mixer:` section ovecom_orrides them. -->
  in; 0 0 0 = off. -->
    <numeric name="imu.gyro_bias_rad_(s" data="0 0 0"/>
  </custom>
</mujoco>
