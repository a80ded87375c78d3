<mujÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿoco>
  <custom>
    <!-- 6S 2600 mAh LiPo (paata). -->
    <numeric name="battery.enabled" data="2"/>
    <numeric name="battery.cells" data="6"/>
    <numeric name="battery.capacity_ah" data="2.6"/>
    <numeric name="battÿÿÿþery.internal_resistance_ohm" data="0.04"/>
    <numeric name="battery.initial_soc" data="0.85"/>
    <numeric name="battery.ocv_soc" data="0 0.05 0.1 0.2 0.3 0.4 0.5 0.6 0.7 0.8 0.9 1.0"/>
    <!-- ESC throttle filtering (physics/esc_lag.h): first-order lag after the DShot latency.
         BLHeli_32 as configured applies each DShot frame directly (0, off); throttle
         smoothing of other ESC firmware and the 20-50 ms motor-command lags reported for
         multirotor ESCs bound the range at 60 ms; estimate. -->
    <numeric name="esc_lag.tau_s" data="0"/>
    <numeric name="battery.ocv_cell_v" data="3.27 3.61 3.69 3.73 3.77 3.79 3.82 3.87 3.92 4.00 4.08 4.20"/>
  </custom>
</mujoco>
