#!/usr/bin/env bash
# The gap workflow's full evaluation as a campaign that outlives one machine: `hongsim gap-eval`
# is resumable (a case with a score.json is kept), so the finished cases' scores live in git
# (docs/gap_eval/cases/<id>/score.json, a few kB each) and every run starts from them. The bulky
# per-case data (measured logs, replays, reports) stays in the work directory.
#   scripts/gap_eval_campaign.sh [gap-eval options...]    e.g. --only stand --seeds 5
# Results: docs/gap_eval/gap_eval.json and gap_eval.md (all cases finished so far).
set -euo pipefail
cd "$(dirname "$0")/.."
archive=docs/gap_eval
work="${GAP_EVAL_WORK:-out/gap_eval_campaign}"
mkdir -p "$work/cases" "$archive/cases"
# Seed the work directory with the archived scores (never overwrite a newer one there).
for f in "$archive"/cases/*/score.json; do
  [ -e "$f" ] || continue
  id=$(basename "$(dirname "$f")")
  [ -e "$work/cases/$id/score.json" ] || { mkdir -p "$work/cases/$id"; cp "$f" "$work/cases/$id/score.json"; }
done
status=0
build/hongsim gap-eval --out "$work" "$@" || status=$?
# Archive every finished case (failed ones too: their score.json carries the error and is retried).
for f in "$work"/cases/*/score.json; do
  [ -e "$f" ] || continue
  id=$(basename "$(dirname "$f")")
  mkdir -p "$archive/cases/$id"
  cp "$f" "$archive/cases/$id/score.json"
done
for f in gap_eval.json gap_eval.md; do [ -e "$work/$f" ] && cp "$work/$f" "$archive/$f"; done
exit $status
