base: [common/cea.yaml, wind_step_y.yaml]
name: wind_step_y_cea
