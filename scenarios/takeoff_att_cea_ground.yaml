base: [common/cea.yaml, takeoff_att.yaml]
name: takeoff_att_cea_ground
