base: [common/cea.yaml, wind_step_x.yaml]
name: wind_step_x_cea
