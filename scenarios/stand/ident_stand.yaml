# Stand identification protocol (issue 12 §2 `synth --stand`): one rotor on the 6-axis load
# cell (mjcf/test_stand.xml), 11.5 s, for the library entries a stand can see (gap/library.yaml):
#   esc_lag.tau_s, encoder.filter_delay_s, encoder.offset_residual_deg,
#   blade_hinge.frictionloss_nm, blade_mass_imbalance.delta_kg,
#   rotor_thrust_loss.fraction (the stand's rotor is rotor 1: only the first value acts),
#   battery.internal_resistance_ohm.
# C 0.56 is the stand's hover throttle (11 N, tests/stand_regression_test.cpp); A 0.08 is inside
# the mixer's linear range (A_max 0.1). The law's gamma0 is the aircraft's mixer.gamma0_deg.
# Each segment is long enough for the rotor speed to settle (its mean step delay is ~85 ms)
# before the next change, so each segment has a transient and a steady part.
name: ident_stand
spin_up: 0.6
# Changes come at their times. The lead-lag transient a change sets off depends on the rotor's
# angle at that instant; `hongsim gap` replays the protocol with the model's rotor turned to the
# angle the record logged at each change (gap/stand_log.h, docs/gap.md session 11).
load_cell_rate_hz: 1000
segments:
  # Throttle steps without cyclic, down and up. The speed and current transients carry the ESC
  # lag (it adds its tau to the speed's mean delay); the steady levels carry the pack's sag
  # (battery_v falls with battery_a along its internal resistance) and a thrust loss (less
  # thrust per throttle, and a lighter-loaded rotor turns faster). The blade imbalance shows as
  # the 1/rev in-plane force, growing with omega^2 across the three speeds.
  - {duration: 1.0, throttle: 0.56}
  - {duration: 0.8, throttle: 0.45}
  - {duration: 0.8, throttle: 0.70}
  - {duration: 0.8, throttle: 0.56}
  # Cyclic at hover, at four phases. An encoder offset turns the moment by its angle, an encoder
  # delay by omega tau, an ESC lag by atan(omega tau) while it shrinks it to 1/sqrt(1 + (omega
  # tau)^2); four phases tell a turned moment from a phase-dependent one (the hinge stops, the
  # imbalance's beat with the law).
  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 0}
  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 90}
  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 180}
  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 270}
  # Cyclic at a lower and a higher rotor speed (362 and 783 rad/s against 544 at hover): the
  # encoder delay's and the ESC lag's rotation scale with omega, the offset's does not; the
  # moment's size against the thrust tells a thrust loss (both fall together) from a lag or
  # friction (the moment alone). A at most ~0.15 C: at A = 0.08 on C = 0.40 (and 0.14 on 0.56)
  # the lead-lag motion breaks into a ~30-50 N rotating in-plane force that rings on for
  # seconds, through which any small change of the model changes the rest of the record. A
  # throttle step with the cyclic on sets it off too (C 0.35 -> 0.85 at A 0.08: 5 N nominally,
  # 25 N with a 10 % thrust loss), so each speed is reached without cyclic first.
  - {duration: 0.3, throttle: 0.35}
  - {duration: 0.6, throttle: 0.35, amplitude: 0.05, phase_deg: 0}
  - {duration: 0.6, throttle: 0.35, amplitude: 0.05, phase_deg: 90}
  # Down from the low speed's cyclic in two throttle steps, after the lag motion has died out
  # (0.3 s is 7 time constants of the collective mode at 362 rad/s): stepping straight from
  # C 0.35 with A 0.05 to C 0.85 broke the lead-lag motion up into a 20-25 N rotating force for
  # some motors (Kv 420, 438, 456 rpm/V) and not for one 0.005 % off; a straight step from the
  # quiet rotor still did at Kv 432 (docs/gap.md, session 11).
  - {duration: 0.3, throttle: 0.35}
  - {duration: 0.3, throttle: 0.60}
  - {duration: 0.3, throttle: 0.85}
  - {duration: 0.6, throttle: 0.85, amplitude: 0.08, phase_deg: 0}
  - {duration: 0.6, throttle: 0.85, amplitude: 0.08, phase_deg: 90}
  # Amplitude steps at hover: hinge friction is a Coulomb threshold, so it takes a larger share
  # of a small cyclic than of a large one, where an ESC lag or a thrust loss scale the moment by
  # the same factor at every amplitude. 0.11 at most: the moment already saturates there
  # (0.40 / 0.48 / 0.51 N m at A = 0.08 / 0.10 / 0.11), and 0.14 breaks the lead-lag motion (above).
  - {duration: 0.3, throttle: 0.56}
  - {duration: 0.6, throttle: 0.56, amplitude: 0.03, phase_deg: 0}
  - {duration: 0.6, throttle: 0.56, amplitude: 0.11, phase_deg: 0}
  # Back to hover without cyclic: the steady references once more (the pack has drained a little).
  - {duration: 0.6, throttle: 0.56}
