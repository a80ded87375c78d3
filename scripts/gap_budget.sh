#!/usr/bin/env bash
# The gap workflow's speed budget (issue 12 §6): a 20 s flight log, the full library, at most
# 5 min on a 2-core machine. Synthesises a measured and a held-out identification hover with a
# hidden 0.12 kg payload, runs `gap` on the nominal model, and prints the wall time, the replays
# and where the time went (gap.json's wall_s_phases). Run it on an otherwise idle machine.
# Usage: scripts/gap_budget.sh [OUT_DIR] [SCENARIO]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/gap_budget}"
scenario="${2:-scenarios/gap/ident_hover_sea_20s.yaml}"
truth=gap/examples/payload_truth.yaml
build/hongsim synth "$scenario" --truth "$truth" --seed 21 --out "$out/measured" --quiet
build/hongsim synth "$scenario" --truth "$truth" --seed 22 --out "$out/holdout" --quiet
build/hongsim gap --measured "$out/measured/log.csv" --holdout "$out/holdout/log.csv" --scenario "$scenario" \
  --out "$out/gap" --quiet
python3 - "$out/gap/gap.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"gap budget: {j['wall_s']:.0f} s (budget 300 s for a 20 s log), {j['replays']} replays, {j['inputs']['threads']} threads")
for name, s in sorted(j["wall_s_phases"].items(), key=lambda kv: -kv[1]):
    if s >= 0.5:
        print(f"  {name:28s} {s:7.1f} s")
PY
