#!/usr/bin/env bash
# Installs the Debian 12 packages hongsim needs (idempotent; run as root or with sudo)
# and builds the project into ./build (Release).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config
  libmujoco-dev libmujoco-samples   # physics (MuJoCo 2.2.2) and mujoco-testxml/simulate
  libqhull-dev                      # named by the mujoco CMake config as an include dir
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev     # tests and micro-benchmarks
  libosmesa6-dev ffmpeg             # off-screen rendering and video
  libpng-dev                        # PNG stills (strobe, posters)
  gnuplot-nox                       # PNG plots (pngcairo terminal)
  libceres-dev                      # gap workflow: nonlinear least squares and covariances
  slurm-wlm munge                   # hongsim sweep --backend slurm, and its single-node test
  libtinyxml2-dev                   # model variants generated from the MJCF (quasi_steady, blade flap)
  clang libclang-rt-14-dev          # the fuzz targets (libFuzzer, scripts/fuzz.sh)
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
