#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages, as root), configures and builds sailforce into
# build/ (Release). Safe to re-run: an up-to-date build does nothing.
#   BUILD_DIR=build-x scripts/setup.sh     another build directory
#   CMAKE_ARGS="-DSAILFORCE_SANITIZE=ON"   extra configure arguments
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev libboost-filesystem-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  liberfa-dev zlib1g-dev libgsl-dev gnuplot-nox
  # the Python module (docs/python.md), its tests and examples
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-pandas)
# shellcheck source=scripts/lib/apt.sh
source scripts/lib/apt.sh
ensure_packages setup "${PACKAGES[@]}"

BUILD_DIR="${BUILD_DIR:-build}"
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
