base: [../common/cea.yaml, step_x.yaml]
name: tuning_step_x_cea
