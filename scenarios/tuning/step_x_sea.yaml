base: [../common/sea.yaml, step_x.yaml]
name: tuning_step_x_sea
