# Wind identification flight for the gap workflow (`steady_wind`): the SEA hover of
# ident_hover.yaml with yaw steps. A wind is fixed in the world, so turning the aircraft turns it
# in the body: a wind along the span at one heading (little drag, seen mostly in the rotors'
# vibration, which is even in the wind and so cannot give its sign) is across the wing at the
# next, where the drag tilts the aircraft into it. A centre-of-mass offset or a gyro bias turns
# with the body instead.
base: [../common/sea.yaml, ident_hover.yaml]
name: ident_wind_sea
experiment: ident_wind
trajectory:
  type: steps
  waypoints:
    - {t: 0, position: [0, 0, 1.0], yaw_deg: 90}
    - {t: 2, position: [0.3, 0, 1.0], yaw_deg: 150}
    - {t: 4.5, position: [0.3, 0, 1.3], yaw_deg: 30}
    - {t: 7, position: [0.3, 0.3, 1.3], yaw_deg: 90}
