base: [common/sea.yaml, wind_step_x.yaml]
name: wind_step_x_sea
