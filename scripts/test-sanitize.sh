#!/usr/bin/env bash
# The whole default test suite (ctest -LE long) under AddressSanitizer + UndefinedBehaviorSanitizer
# (docs/hardening.md). Builds build-asan/ (RelWithDebInfo with -O1 -g1, -DSAILFORCE_SANITIZE=ON: the host, the
# apps, the tests and every plugin module, so that Boost.DLL-loaded code is instrumented too).
# Any sanitizer report stops the process that made it (halt_on_error / -fno-sanitize-recover), so
# the test fails. Run by .ci/run when present; by hand: scripts/test-sanitize.sh [ctest args].
#   BUILD_DIR=build-asan2 scripts/test-sanitize.sh    another build directory
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
built=""
report() { local end; end=$(date +%s); echo "test-sanitize: build $(( ${built:-$end} - start )) s, tests $(( end - ${built:-$end} )) s, total $((end - start)) s"; }
trap report EXIT

BUILD_DIR="${BUILD_DIR:-build-asan}"
# setup.sh installs what is missing and builds (same packages as the normal build).
BUILD_DIR="$BUILD_DIR" BUILD_TYPE=RelWithDebInfo CMAKE_ARGS="-DSAILFORCE_SANITIZE=ON" bash scripts/setup.sh
built=$(date +%s)

# detect_leaks: LeakSanitizer on (the default on Linux, said here to be explicit).
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:exitcode=86:detect_leaks=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# --timeout: the slowest test (Sweep.QuickSweepEndToEnd) takes ~160 s here, ~3x its Release time.
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" -LE long --timeout 1200 "$@"
