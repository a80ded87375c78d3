#!/usr/bin/env bash
# The libFuzzer targets of fuzz/ (issue 16 §1): builds them with clang under ASan + UBSan into
# build-sanitize/ (scripts/sanitized_build.sh), then runs each for SECONDS (default 600) or RUNS executions, whichever comes
# first, on a working corpus in out/fuzz/corpus/<target> seeded from the repo's own files
# of that kind and fuzz/corpus/<target>.
# Findings (crash-*, timeout-*, oom-*) go to out/fuzz/artifacts/<target>/; each run's final
# statistics to out/fuzz/<target>.log. Exit status 1 if any target found something.
#   scripts/fuzz.sh [SECONDS [RUNS]]       e.g. scripts/fuzz.sh 30   (the CI smoke)
#   FUZZ_TARGETS="scenario mjcf" scripts/fuzz.sh 600                (some targets only)
#   FUZZ_SEED=1 scripts/fuzz.sh 300 2000    (the CI smoke: a fixed seed and a fixed number of
#                                            inputs, so every run tries the same ones)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
runs="${2:--1}"
seed_arg=()
if [ -n "${FUZZ_SEED:-}" ]; then seed_arg=(-seed="$FUZZ_SEED"); fi
read -r -a targets <<< "${FUZZ_TARGETS:-scenario overlay flight_log stand_log sweep_spec mjcf measured_metrics}"
# Seeds: the repo's own files of each kind, plus fuzz/corpus/<target> (two-file inputs, logs).
declare -A seeds=([scenario]="scenarios scenarios/common scenarios/gap" [overlay]="gap/examples"
                  [sweep_spec]="scenarios/sweeps" [mjcf]="mjcf" [flight_log]="" [stand_log]=""
                  [measured_metrics]="measured")
# abort_on_error: a report is a crash libFuzzer saves. Leaks are checked per input.
export ASAN_OPTIONS="abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp"
scripts/sanitized_build.sh "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
  corpus="out/fuzz/corpus/$t" artifacts="out/fuzz/artifacts/$t/"
  mkdir -p "$corpus" "$artifacts"
  # -timeout: a hang is an input taking over 10 s; -rss_limit_mb/-malloc_limit_mb: unbounded
  # allocation is a finding; -max_len: inputs up to 64 kB (a few hundred log rows).
  # shellcheck disable=SC2086  # the seed directories are a word list
  if ! "build-sanitize/fuzz/fuzz_$t" "$corpus" "fuzz/corpus/$t" ${seeds[$t]} -max_total_time="$seconds" -runs="$runs" "${seed_arg[@]}" \
       -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 \
       -artifact_prefix="$artifacts" > "out/fuzz/$t.log" 2>&1; then
    status=1
    echo "fuzz_$t: FOUND SOMETHING (out/fuzz/$t.log, $artifacts)"
    grep -E "ERROR|SUMMARY|^    #[0-9]+ .* in hongsim" "out/fuzz/$t.log" | head -20 || true
  fi
  stats=$(grep -E "^stat::(number_of_executed_units|peak_rss_mb)" "out/fuzz/$t.log" | tr '\n' ' ')
  cov=$(grep -oE "cov: [0-9]+ ft: [0-9]+" "out/fuzz/$t.log" | tail -1)
  echo "fuzz_$t: $stats $cov"
done
exit $status
