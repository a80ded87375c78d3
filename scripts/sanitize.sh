#!/usr/bin/env bash
# The fast test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 16 §2), in the
# sanitized tree build-sanitize/ (scripts/sanitized_build.sh, shared with the fuzz targets).
# Any report fails the test that triggers it.
#   scripts/sanitize.sh [ctest options...]
set -euo pipefail
cd "$(dirname "$0")/.."
# Leaks at exit are not what this checks (detect_leaks=0: libgfortran, under Ceres, leaks a few
# bytes at start-up, and the build's test discovery runs the test binary); every other report
# is fatal.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
scripts/sanitized_build.sh hongsim hongsim_tests
ctest --test-dir build-sanitize -L fast --output-on-failure -j"$(nproc)" "$@"
