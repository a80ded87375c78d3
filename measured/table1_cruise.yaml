# Table I's cruise and the transition (issue 14, case B): the paper's numbers for the aircraft in
# fixed-wing flight, against hongsim's airframe, whose wing sizes and polar are estimates
# (docs/airframe.md). Fit on Table I's currents; held out: the transition's end state and the
# paper's flight statistics in the fan's wind, where the wing meets the air in hover.
# Uncertainties (estimates, stated):
#   - Table I rounds to 1 A, and neither the pack's state of charge (22.2-25.2 V under load, so
#     +-6 % in current at a given power) nor the cruise's wind is given: 1 A;
#   - the transition's pitch: the paper commands -65 deg and reports reaching it (Fig. 13);
#     issue #3 required 2 deg: 1 deg;
#   - the flight statistics are single flights in a fan's wind the paper does not map; their
#     flight-to-flight spread is not given: 30 % of the value.
# Not metrics here: Table I's mass (2.25 kg) and span (1.07 m) and the cruise speed (9 m/s) are
# the model's inputs and the flight's command, equal by construction (docs/validation.md).
name: table1_cruise
description: Table I's hover and cruise currents, the transition's end and the wind flights against hongsim's airframe
metrics:
  - id: cruise_current_a
    value: 9.0
    sigma: 1.0
    unit: A
    source: paper Table I, cruise current 9 A at the cruise speed 9 m/s
    run: ../scenarios/cruise_sea.yaml
    metric: battery_a_mean
  - id: hover_current_a
    value: 12.0
    sigma: 1.0
    unit: A
    source: paper Table I, hover current 12 A
    run: ../scenarios/cruise_sea.yaml
    metric: hover_battery_a_mean
  - id: transition_pitch_min_deg
    value: -65.0
    sigma: 1.0
    unit: deg
    source: paper §IV-D, the transition to pitch -65 deg at 9.6 m/s
    holdout: true
    run: ../scenarios/transition_sea.yaml
    metric: pitch_min_deg
  - id: wind_hover_sea_pitch_err_max_deg
    value: 4.08
    sigma: 1.22
    unit: deg
    source: paper §IV-C (hover in a 4.5 m/s fan gust, Fig. 9), SEA maximum pitch error 4.08 deg
    holdout: true
    run: ../scenarios/wind_hover_sea.yaml
    metric: pitch_err_max_deg
  - id: wind_hover_cea_pitch_err_max_deg
    value: 5.78
    sigma: 1.73
    unit: deg
    source: paper §IV-C (hover in a 4.5 m/s fan gust, Fig. 9), CEA maximum pitch error 5.78 deg
    holdout: true
    run: ../scenarios/wind_hover_cea.yaml
    metric: pitch_err_max_deg
  - id: wind_step_y_sea_yaw_err_max_deg
    value: 8.4
    sigma: 2.5
    unit: deg
    source: paper §IV-C (stepping back into the fan's wind from the side), SEA maximum yaw error 8.4 deg
    holdout: true
    run: ../scenarios/wind_step_y_sea.yaml
    metric: yaw_err_max_deg
  - id: wind_step_y_cea_yaw_err_max_deg
    value: 22.1
    sigma: 6.6
    unit: deg
    source: paper §IV-C (stepping back into the fan's wind from the side), CEA maximum yaw error 22.1 deg
    holdout: true
    run: ../scenarios/wind_step_y_cea.yaml
    metric: yaw_err_max_deg
