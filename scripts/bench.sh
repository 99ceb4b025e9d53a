#!/usr/bin/env bash
# Builds the Google Benchmark targets (build-bench/, Release) and prints, for every benchmark,
# the median of REPS repetitions and its ratio to a baseline measured in the same command: the
# flat-plate SRP evaluation (BM_Srp), the cheapest force evaluation we have. Ratios, not absolute
# times, are what to compare between runs on these shared, noisy machines.
#   scripts/bench.sh                 all benchmarks, 7 repetitions
#   REPS=15 scripts/bench.sh Gridded only benchmarks whose name matches the regex "Gridded"
#   BENCH_SCALAR=1 scripts/bench.sh  also the scalar path: bench_gridded built again without the
#                                    x86-64-v3 clones and the AVX2 kernel (-DSAILFORCE_NO_SIMD_CLONES,
#                                    what a CPU without AVX2 runs), in build-bench-scalar/
#   BENCH_AVX2=1 scripts/bench.sh    also the AVX2 path: bench_gridded built without the x86-64-v4
#                                    clones (-DSAILFORCE_NO_AVX512_CLONES), what a CPU with AVX2 but
#                                    not AVX-512 runs, in build-bench-avx2/ (on such a CPU the same as
#                                    the first)
# Then the default job against the two-body baseline (below) and the peak memory of a
# gridded-model propagation (GNU time, max resident set size).
set -euo pipefail
cd "$(dirname "$0")/.."
REPS="${REPS:-7}"
FILTER="${1:-.}"
BUILD_DIR="${BENCH_BUILD_DIR:-build-bench}"
# shellcheck source=scripts/lib/apt.sh
source scripts/lib/apt.sh
ensure_packages bench python3 time
BUILD_DIR="$BUILD_DIR" CMAKE_ARGS="-DSAILFORCE_BUILD_BENCHMARKS=ON -DSAILFORCE_BUILD_TESTS=OFF" bash scripts/setup.sh
# The other code paths of bench_gridded, each a build of its own: "name flag" (BENCH_SCALAR=1,
# BENCH_AVX2=1 above), built here and timed with the others below.
paths=()
[[ "${BENCH_SCALAR:-0}" == 1 ]] && paths+=("scalar -DSAILFORCE_NO_SIMD_CLONES")
[[ "${BENCH_AVX2:-0}" == 1 ]] && paths+=("avx2 -DSAILFORCE_NO_AVX512_CLONES")
for path in ${paths[@]+"${paths[@]}"}; do
  read -r name flag <<<"$path"
  cmake -S . -B "${BUILD_DIR}-$name" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSAILFORCE_BUILD_BENCHMARKS=ON \
    -DSAILFORCE_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS="$flag" >/dev/null
  cmake --build "${BUILD_DIR}-$name" --target bench_gridded >/dev/null
done

out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
# The baseline runs in the same command, before and after the others (noise drifts over time).
"$BUILD_DIR/bin/bench_radiation" --benchmark_filter='^BM_Srp$' --benchmark_repetitions="$REPS" \
  --benchmark_format=json >"$out/base0.json" 2>/dev/null
for b in "$BUILD_DIR"/bin/bench_*; do
  "$b" --benchmark_filter="$FILTER" --benchmark_repetitions="$REPS" --benchmark_format=json \
    >"$out/$(basename "$b").json" 2>/dev/null
done
for path in ${paths[@]+"${paths[@]}"}; do
  read -r name _ <<<"$path"
  "${BUILD_DIR}-$name/bin/bench_gridded" --benchmark_filter="$FILTER" --benchmark_repetitions="$REPS" \
    --benchmark_format=json >"$out/bench_gridded_$name.json" 2>/dev/null
done
"$BUILD_DIR/bin/bench_radiation" --benchmark_filter='^BM_Srp$' --benchmark_repetitions="$REPS" \
  --benchmark_format=json >"$out/base1.json" 2>/dev/null

python3 - "$out" <<'EOF'
import json, pathlib, statistics, sys
d = pathlib.Path(sys.argv[1])
def medians(path):
    runs = {}
    text = path.read_text()
    if not text.strip():  # a program with no benchmark matching the filter prints nothing
        return runs
    for b in json.loads(text)["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
        runs.setdefault(b["run_name"], []).append(b["real_time"] * scale)
    return {k: statistics.median(v) for k, v in runs.items()}
base = statistics.median([*medians(d / "base0.json").values(), *medians(d / "base1.json").values()])
print(f"baseline BM_Srp median {base:.1f} ns (before and after the others)")
print(f"{'benchmark':58s} {'median':>12s} {'x baseline':>11s}")
for f in sorted(d.glob("bench_*.json")):
    for name, ns in medians(f).items():
        t = f"{ns/1e3:.2f} us" if ns >= 1e3 else f"{ns:.1f} ns"
        print(f"{f.stem + ':' + name:58s} {t:>12s} {ns/base:11.1f}")
EOF

# The default job against the bare two-body Odeint run of the same span and tolerance
# (bench_rhs BM_TwoBodyDopri5Job): medians of JOB_REPS runs, wall and CPU (user + sys) time,
# and the job's ratio to the baseline, both measured here and now. JOB_BASE_BIN=path/to/sailprop
# (e.g. a build of another commit) alternates its runs with build/bin/sailprop's and prints both.
JOB_REPS="${JOB_REPS:-7}"
JOB_BASE_BIN="${JOB_BASE_BIN:-}"
[[ -x build/bin/sailprop ]] || bash scripts/setup.sh
bins=(build/bin/sailprop)
[[ -n "$JOB_BASE_BIN" ]] && bins=("$JOB_BASE_BIN" build/bin/sailprop)
for ((k = 0; k < JOB_REPS; k++)); do
  for ((b = 0; b < ${#bins[@]}; b++)); do
    /usr/bin/time -f "%e %U %S %M" -o "$out/job$b.$k.time" "${bins[$b]}" --log-level warn run \
      share/scenarios/acs3-orbit-raising.toml -o "$out/job$b" >"$out/job$b.$k.log"
  done
done
"$BUILD_DIR/bin/bench_rhs" --benchmark_filter='^BM_TwoBodyDopri5Job$' --benchmark_repetitions="$REPS" \
  --benchmark_format=json >"$out/twobody.json" 2>/dev/null
python3 - "$out" "$JOB_REPS" "${bins[@]}" <<'EOF2'
import json, pathlib, re, statistics, sys
d, n, bins = pathlib.Path(sys.argv[1]), int(sys.argv[2]), sys.argv[3:]
tb = [b["real_time"] for b in json.loads((d / "twobody.json").read_text())["benchmarks"]
      if b.get("run_type") != "aggregate"]
base_ms = statistics.median(tb)
print(f"bare two-body dopri5, same span and tolerance: median {base_ms:.1f} ms")
for b, name in enumerate(bins):
    wall, cpu, rss = [], [], []
    for k in range(n):
        e, u, s, m = (d / f"job{b}.{k}.time").read_text().split()[-4:]
        wall.append(float(e)); cpu.append(float(u) + float(s)); rss.append(int(m))
    evals = re.search(r"evaluations (\d+)", (d / f"job{b}.0.log").read_text()).group(1)
    w, c = statistics.median(wall), statistics.median(cpu)
    print(f"default job ({name}, acs3-orbit-raising, {evals} evaluations, {n} runs): median wall {w:.3f} s, "
          f"cpu {c:.3f} s, peak RSS {max(rss)} KB; / two-body = {1e3 * w / base_ms:.1f}x wall, "
          f"{1e3 * c / base_ms:.1f}x cpu")
EOF2

# Peak memory of one propagation with the gridded model (1 day to keep it short).
if [[ -f share/scenarios/acs3-orbit-raising-gridded.toml ]]; then
  tmp="$out/mem.toml"
  sed 's/^duration_days *=.*/duration_days = 1.0/' share/scenarios/acs3-orbit-raising-gridded.toml >"$tmp"
  [[ -x build/bin/sailprop ]] || bash scripts/setup.sh
  /usr/bin/time -v build/bin/sailprop --log-level warn run "$tmp" -o "$out/mem" 2>"$out/time.txt" >/dev/null
  grep -E "Maximum resident|Elapsed" "$out/time.txt" | sed 's/^\s*/gridded 1-day run: /'
fi
