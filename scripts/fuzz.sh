#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (build-fuzz/) and runs each for
# FUZZ_SECONDS (default 60) from the seed corpus in tests/fuzz/corpus/. Fails if a target finds a
# crash, a sanitizer report, an undocumented exception, a timeout or an out-of-memory; the input
# is kept in build-fuzz/artifacts/. Run by .ci/run when present. By hand (docs/hardening.md):
#   FUZZ_SECONDS=3600 scripts/fuzz.sh              one hour per target
#   FUZZ_TARGETS=fuzz_map scripts/fuzz.sh          one target
#   build-fuzz/fuzz_scenario build-fuzz/artifacts/scenario-crash-...   replay a finding
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
SECONDS_PER_TARGET="${FUZZ_SECONDS:-60}"
BUILD_DIR="${FUZZ_BUILD_DIR:-build-fuzz}"
TARGETS=(${FUZZ_TARGETS:-fuzz_scenario fuzz_map})

# shellcheck source=scripts/lib/apt.sh
source scripts/lib/apt.sh
command -v clang++ >/dev/null 2>&1 || install_packages fuzz clang
# libFuzzer's runtime comes with compiler-rt (libclang-rt-N-dev); some installs lack it.
probe=$(mktemp -d)
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe/p.cpp"
if ! clang++ -fsanitize=fuzzer,address "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1; then
  install_packages fuzz libclang-rt-dev  # the libFuzzer runtime
fi
rm -rf "$probe"

CC=clang CXX=clang++ cmake -S tests/fuzz -B "$BUILD_DIR" -G Ninja >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)" --target "${TARGETS[@]}"
built=$(date +%s)

mkdir -p "$BUILD_DIR/artifacts"
status=0
for t in "${TARGETS[@]}"; do
  case "$t" in
    fuzz_scenario) corpus=scenario; extra=(-max_len=65536 -dict=tests/fuzz/scenario.dict) ;;
    fuzz_map) corpus=map; extra=(-max_len=16384) ;;
    *) echo "fuzz: unknown target $t"; exit 2 ;;
  esac
  # New inputs go to the build tree's working corpus; the seeds in the source tree stay as they are.
  work="$BUILD_DIR/corpus/$corpus"
  mkdir -p "$work"
  log="$BUILD_DIR/$t.log"
  echo "fuzz: $t for ${SECONDS_PER_TARGET} s (log $log)"
  set +e
  ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}" \
  UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}" \
    "$BUILD_DIR/$t" "$work" "tests/fuzz/corpus/$corpus" "${extra[@]}" \
      -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$BUILD_DIR/artifacts/$corpus-" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  if [[ $rc -ne 0 ]]; then
    echo "fuzz: $t FOUND A PROBLEM (exit $rc) after $execs runs; input in $BUILD_DIR/artifacts/:"
    grep -E 'ERROR|SUMMARY|==[0-9]+==|terminate called|what\(\)|Test unit written' "$log" | head -20 || tail -30 "$log"
    status=1
  else
    echo "fuzz: $t clean: $execs runs in ${SECONDS_PER_TARGET} s, $cov"
  fi
done
end=$(date +%s)
echo "fuzz: build $((built - start)) s, fuzzing $((end - built)) s"
exit $status
