#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole default test suite (CTest: every test but
# those labelled "long"). Extra arguments go to ctest; with a label selection of your own the
# default exclusion is dropped, so `scripts/test.sh -L long` runs the long checks (one start date
# of the paper's grid against the paper's figures, ≈ 2 min on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
labels=(-LE long)
for a in "$@"; do
  case "$a" in -L | -L* | --label-regex*) labels=() ;; esac
done
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "${labels[@]}" "$@"
