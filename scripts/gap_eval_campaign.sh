#!/usr/bin/env bash
# The gap workflow's full evaluation as a campaign that outlives one machine: `hongsim gap-eval`
# is resumable (a case with a score.json is kept), so the finished cases' scores live in git
# (docs/gap_eval/cases/<id>/score.json, a few kB each) and every run starts from them. The bulky
# per-case data (measured logs, replays, reports) stays in the work directory.
#   scripts/gap_eval_campaign.sh [gap-eval options...]    e.g. --only stand --seeds 5
# Results: docs/gap_eval/gap_eval.json and gap_eval.md: every finished case of the full plan,
# and how many are still to run. HONGSIM=path runs another binary (a frozen copy, so that a
# rebuild of build/ during a campaign of hours does not change its cases halfway).
set -euo pipefail
cd "$(dirname "$0")/.."
hongsim="${HONGSIM:-build/hongsim}"
archive=docs/gap_eval
work="${GAP_EVAL_WORK:-out/gap_eval_campaign}"
mkdir -p "$work/cases" "$archive/cases"
# Seed the work directory with the archived scores (never overwrite a newer one there).
for f in "$archive"/cases/*/score.json; do
  [ -e "$f" ] || continue
  id=$(basename "$(dirname "$f")")
  [ -e "$work/cases/$id/score.json" ] || { mkdir -p "$work/cases/$id"; cp "$f" "$work/cases/$id/score.json"; }
done
# Archive every finished case (failed ones too: their score.json carries the error and is
# retried), every 30 s while gap-eval runs, so a killed campaign keeps what it finished.
archive_scores() {
  for f in "$work"/cases/*/score.json; do
    [ -e "$f" ] || continue
    id=$(basename "$(dirname "$f")")
    cmp -s "$f" "$archive/cases/$id/score.json" 2>/dev/null && continue
    mkdir -p "$archive/cases/$id"
    cp "$f" "$archive/cases/$id/score.json.tmp" && mv "$archive/cases/$id/score.json.tmp" "$archive/cases/$id/score.json"
  done
}
"$hongsim" gap-eval --out "$work" "$@" &
pid=$!
trap 'kill $pid 2>/dev/null; archive_scores' INT TERM
while kill -0 $pid 2>/dev/null; do sleep 30; archive_scores; done
status=0
wait $pid || status=$?
archive_scores
# The campaign's table: every case of the full plan (GAP_EVAL_PLAN_SEEDS seeds, default 5),
# scored where finished, counted where not.
summary="$work/summary"
mkdir -p "$summary"
rm -rf "$summary/cases" && ln -s "$(cd "$work" && pwd)/cases" "$summary/cases"
"$hongsim" gap-eval --out "$summary" --seeds "${GAP_EVAL_PLAN_SEEDS:-5}" --summary-only --quiet > /dev/null
for f in gap_eval.json gap_eval.md; do cp "$summary/$f" "$archive/$f"; done
# The README's table is the campaign's own (between its markers).
awk -v table="$archive/gap_eval.md" '
  /<!-- gap-eval table -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- \/gap-eval table -->/ { skip = 0 }
  !skip' README.md > README.md.tmp && mv README.md.tmp README.md
exit $status
