base: [common/sea.yaml, takeoff_pos.yaml]
name: takeoff_pos_sea
