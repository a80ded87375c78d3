# The flagship gap case's hidden truth (issue 12 §4): the elevons lose 85 % of their slipstream
# dynamic pressure at the floor (k = 0.85; the bundled model's estimate is 1, no penetration).
# `hongsim synth` flies the measured take-offs with it; `hongsim gap` never reads this file.
effects:
  elevon_ground_effect: {k: 0.85}
