#!/usr/bin/env bash
# The gap workflow's flagship case (issue 12 §4, docs/gap.md): two CEA ground take-offs
# "measured" with the elevons' ground effect present (k = 0.85), a nominal model without it;
# `hongsim gap` localises the pitch residual near the ground, names elevon_ground_effect, fits k
# and shows the gap shrink on the held-out take-off. Prints the verdict first.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/gap_demo}"
scenario=scenarios/takeoff_att_cea_ground.yaml
truth=gap/examples/elevon_ground_effect_truth.yaml
build/hongsim synth "$scenario" --truth "$truth" --seed 11 --out "$out/measured" --quiet
build/hongsim synth "$scenario" --truth "$truth" --seed 12 --out "$out/holdout" --quiet
build/hongsim gap --measured "$out/measured/log.csv" --holdout "$out/holdout/log.csv" --scenario "$scenario" \
  --model gap/examples/no_elevon_ground_effect.yaml --out "$out/gap" --quiet > "$out/gap.txt"
sed -n 3p "$out/gap/report.md"
cat "$out/gap.txt"
