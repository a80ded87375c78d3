# Example sweep (`hongsim sweep scenarios/sweeps/hover_mass_wind.yaml --out out/sweep --jobs 2`):
# the SEA hover with a payload heavier than the model and a steady wind, over two seeds.
# 3 masses x 2 random winds x 2 seeds = 12 jobs of a 6 s flight each; out/sweep/sweep.csv holds
# each job's position and attitude errors.
name: hover_mass_wind
command: run
base: ../hover_sea.yaml
set: [duration=6]
seeds: [1, 2]
seed: 7
axes:
  - {key: effects.mass_error.delta_kg, values: [0, 0.1, 0.2]}
  - {key: effects.wind.steady_m_s, random: {count: 2, lo: [-2, -2, 0], hi: [2, 2, 0]}}
