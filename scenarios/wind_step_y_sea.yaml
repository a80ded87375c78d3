base: [common/sea.yaml, wind_step_y.yaml]
name: wind_step_y_sea
