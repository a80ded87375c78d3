base: [common/cea.yaml, takeoff_pos.yaml]
name: takeoff_pos_cea
