# The issue's speed budget for the gap workflow is for a 20 s flight log: ident_hover_sea.yaml's
# steps spread over 20 s, with a fourth back along y and down, so every trim settles for 4 s.
# scripts/gap_budget.sh times the gap workflow on it.
base: ident_hover_sea.yaml
name: ident_hover_sea_20s
duration: 20
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 3, position: [0.5, 0, 1.0], yaw_deg: 90}
    - {t: 7, position: [0.5, 0, 1.4], yaw_deg: 90}
    - {t: 11, position: [0.5, 0.5, 1.4], yaw_deg: 90}
    - {t: 15, position: [0, 0.5, 1.0], yaw_deg: 90}
