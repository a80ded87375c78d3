# The lag angle gamma0 of the real rotor (issue 14, case A): the only stand measurements of this
# hardware outside the paper's figures. The HKU PULSAR firmware (lawrence-cn/PULSAR_PX4,
# src/drivers/dshot/swashplateless/) is from the paper's lab and flies the same T-Motor MN5006
# on DShot with an AS5600 read at 910 Hz; its authors calibrated the lag compensation of the
# cyclic law on a 6-axis force stand, and the firmware carries the result:
#   - MF1302 propeller (the blades hongsim's rotor is calibrated to, DESIGN §4):
#       143 deg at DShot throttle 1050, 165 deg for 1200-1300, 177 deg (3.09 rad) at 1436 = 11.8 N;
#   - MF1503 108 deg and MF1604 60 deg at 1200-1300 (other propellers: not used here);
#   - an earlier, commented-out law from the same stand: gamma0 = rpm * 0.0228 - 41.965 deg
#     above 2000 rpm.
# Operating points: DShot throttle t maps to (t - 48) / 1999 of full throttle; at these speeds a
# voltage-driven motor turns the propeller about in proportion to throttle, so thrust goes as
# throttle squared: 1050 -> 11.8 * (0.501 / 0.694)^2 = 6.15 N, 1250 -> 8.85 N. An exponent of
# 1.7-2.2 moves these by about 0.7 N, about 1 deg of gamma0 on the model's slope.
# Uncertainties (estimates, stated): the firmware's angles are calibrations rounded to a few
# degrees; a difference of two carries about 7 deg, the 1200-1300 plateau 3 deg more. The
# absolute angle also holds the encoder's zero and this propeller's blades against the model's
# (the three propellers at one throttle span 60-165 deg): 40 deg. The earlier law is from an
# earlier build: 25 %.
# The throttle at 11.8 N: DShot 1436 is 0.694 of full throttle on PULSAR's supply, which the
# firmware does not state; a 6S pack between 22.2 and 25.2 V under load and the ESC's throttle
# curve: 0.07.
name: pulsar_lag_angle
description: PULSAR_PX4's stand-calibrated lag compensation of the MN5006 / MF1302 rotor against hongsim's stand
metrics:
  # The change of gamma0 with rotor speed: the robust quantity (encoder zero and propeller cancel).
  - id: gamma0_rise_dshot1050_to_1436
    value: 34            # 177 - 143
    sigma: 8
    unit: deg
    source: PULSAR_PX4 swashplateless driver, MF1302 lag compensation 143 deg at DShot 1050 and 177 deg at 1436 (11.8 N)
    stand: gamma0_deg
    at: {thrust_n: 11.8}
    relative_to: {thrust_n: 6.15}
  - id: gamma0_rise_dshot1050_to_1250
    value: 22            # 165 - 143
    sigma: 10
    unit: deg
    source: PULSAR_PX4 swashplateless driver, MF1302 lag compensation 143 deg at DShot 1050 and 165 deg for 1200-1300
    stand: gamma0_deg
    at: {thrust_n: 8.85}
    relative_to: {thrust_n: 6.15}
  # Held out: the earlier law's slope, and the absolute angle.
  - id: gamma0_slope_earlier_law
    value: 0.0228
    sigma: 0.0057
    unit: deg/rpm
    source: PULSAR_PX4 swashplateless driver, commented-out law rpm * 0.0228 - 41.965 deg above 2000 rpm
    holdout: true
    stand: gamma0_deg
    at: {thrust_n: 11.8}
    relative_to: {thrust_n: 6.15}
    per: speed_rpm
  - id: gamma0_at_11n8
    value: 177
    sigma: 40
    unit: deg
    source: PULSAR_PX4 swashplateless driver, MF1302 lag compensation 3.09 rad at DShot 1436 = 11.8 N
    holdout: true
    stand: gamma0_deg
    at: {thrust_n: 11.8}
  - id: throttle_at_11n8
    value: 0.694         # (1436 - 48) / 1999
    sigma: 0.07
    unit: "1"
    source: PULSAR_PX4 swashplateless driver, DShot throttle 1436 = 11.8 N with the MF1302
    holdout: true
    stand: throttle
    at: {thrust_n: 11.8}
