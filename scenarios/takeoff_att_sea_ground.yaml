base: [common/sea.yaml, takeoff_att.yaml]
name: takeoff_att_sea_ground
