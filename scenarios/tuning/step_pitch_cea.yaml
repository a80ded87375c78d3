base: [../common/cea.yaml, step_pitch.yaml]
name: tuning_step_pitch_cea
