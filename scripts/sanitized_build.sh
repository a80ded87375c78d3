#!/usr/bin/env bash
# The sanitized build tree build-sanitize/ (clang, ASan + UBSan, libFuzzer coverage), shared by
# scripts/fuzz.sh (the fuzz targets) and scripts/sanitize.sh (the fast suite): configured the
# same way by both, so neither rebuilds what the other built.
#   scripts/sanitized_build.sh TARGET...
set -euo pipefail
cd "$(dirname "$0")/.."
# Line tables only: enough for a symbolized report, a third of the compile time of -g.
CC=clang CXX=clang++ cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHONGSIM_FUZZ=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" >/dev/null
cmake --build build-sanitize -j"$(nproc)" --target "$@"
