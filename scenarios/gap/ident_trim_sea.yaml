# Trim identification flight for the gap workflow (`com_offset`): the SEA hover of
# ident_hover.yaml with gentle moves only: a climb (the trim moment of an offset centre of
# mass grows with thrust), 0.15 m steps along x and y and a yaw step. A centre of mass 1.7 cm
# off already takes half the cyclic's authority in hover (A = 0.05 of A_max = 0.1), and the
# identification hover's 0.5 m steps then saturate it: the closed loop becomes so sensitive to
# noise that a record and its model part by 4 cm where another seed parts by 0.5 cm, and no
# fit can tell the offset from that (docs/gap.md, session 10).
base: [../common/sea.yaml, ident_hover.yaml]
name: ident_trim_sea
experiment: ident_trim
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 2, position: [0, 0, 1.4], yaw_deg: 90}
    - {t: 4.5, position: [0.15, 0, 1.4], yaw_deg: 90}
    - {t: 6.5, position: [0.15, 0.15, 1.4], yaw_deg: 90}
    - {t: 8.5, position: [0.15, 0.15, 1.4], yaw_deg: 120}
