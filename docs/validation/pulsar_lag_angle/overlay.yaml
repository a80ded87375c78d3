# hongsim gap --metrics pulsar_lag_angle.yaml: verdict named
# motor_esc.latency_s = 0.004765 +- 0.00086
effects:
  motor_esc:
    latency_s: 0.0047647114377067645
