base: [../common/sea.yaml, step_pitch.yaml]
name: tuning_step_pitch_sea
