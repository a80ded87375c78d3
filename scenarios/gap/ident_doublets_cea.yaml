# Identification flight for the elevon servos (gap workflow, `servo_rate_limit`,
# `servo_backlash`): the CEA hover of ident_hover.yaml with yaw doublets (+-30 deg, 0.5 s
# apart) before and after each position step. Under CEA yaw is the elevons' differential
# deflection, so every doublet drives both servos fast through a reversal: a rate limit shows
# on the fast edges, a deadband on every reversal. The identification hover alone moves the
# elevons so gently that neither effect clears the noise floor (docs/gap.md, session 9).
base: [../common/cea.yaml, ident_hover.yaml]
name: ident_doublets_cea
experiment: ident_doublets
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 1.0, position: [0, 0, 1.0], yaw_deg: 120}
    - {t: 1.5, position: [0, 0, 1.0], yaw_deg: 60}
    - {t: 2.0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 3.0, position: [0.5, 0, 1.0], yaw_deg: 90}
    - {t: 5.0, position: [0.5, 0, 1.0], yaw_deg: 60}
    - {t: 5.5, position: [0.5, 0, 1.0], yaw_deg: 120}
    - {t: 6.0, position: [0.5, 0, 1.0], yaw_deg: 90}
    - {t: 7.0, position: [0.5, 0.5, 1.4], yaw_deg: 90}
    - {t: 8.5, position: [0.5, 0.5, 1.4], yaw_deg: 115}
    - {t: 9.0, position: [0.5, 0.5, 1.4], yaw_deg: 65}
    - {t: 9.5, position: [0.5, 0.5, 1.4], yaw_deg: 90}
