<mujoco>
  <custom>
    <!-- KST DS215MG V3.0 elevon servos, driven by 50 Hz PWM (paper): 0.08 s/60 deg at 6 V
         (datasheet class) = 750 deg/s; deadband 1 us of the 1000 us span (~0.1 deg);
         +-30 deg deflection (mechanical stop of the elevon linkage, estimate). -->
    <numeric name="servo.enabled" data="1"/>
    <numeric name="servo.update_hz" data="50"/>
    <numeric name="servo.rate_limit_deg_s" data="750"/>
    <numeric name="servo.deadband_deg" data="0.1"/>
    <numeric name="servo.max_deflection_deg" data="30"/>
    <!-- Pixhawk 4 mini IMU (ICM-20689 / BMI055 class) sampled at 1 kHz (paper). Noise:
         datasheet density + 40 % (gyro) / 50 % (accel) for airframe vibration; bias after
         calibration and bias walk: estimates (RotorS/PX4-Gazebo defaults class). -->
    <numeric name="imu.rate_hz" data="1000"/>
    <numeric name="imu.gyro_noise_density" data="2.0e-4"/>
    <numeric name="imu.accel_noise_density" data="1.5e-3"/>
    <numeric name="imu.gyro_bias_sigma" data="1.75e-3"/>
    <numeric name="imu.accel_bias_sigma" data="0.02"/>
    <numeric name="imu.gyro_bias_walk" data="3.9e-5"/>
    <numeric name="imu.accel_bias_walk" data="6e-3"/>
    <!-- Constant, uncalibrated gyro offset (body frame, rad/s) on top of the random turn-on
         bias, which the flight software's calibration knows and this one it does not.
         Range +-0.1 rad/s (5.7 deg/s): the ICM-20689's uncalibrated zero-rate offset
         tolerance (+-5 deg/s, datasheet) with margin; 0 0 0 = off. -->
    <numeric name="imu.gyro_bias_rad_s" data="0 0 0"/>
  </custom>
</mujoco>
