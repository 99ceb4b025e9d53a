#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole default test suite (CTest, label-free
# tests and label "unit"; the long checks have the label "long": scripts/test.sh -L long).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" -LE long "$@"
