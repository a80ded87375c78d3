# hongsim gap --metrics pulsar_lag_angle.yaml: verdict named
# motor_esc.latency_s = 0.00445 +- 0.00084
effects:
  motor_esc:
    latency_s: 0.0044496605121918872
