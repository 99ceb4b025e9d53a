#!/usr/bin/env bash
# The MPI sweep runner against the threaded sweep on one sweep file:
#   compare_mpi.sh SAILPROP SAILPROP_MPI SWEEP_FILE WORK_DIR [NP]
# 1. `sailprop sweep` (threads) and `mpirun -np NP sailprop-mpi` (NP-1 worker ranks) give the
#    same results: cases.csv and cases.jsonl without the run-time column, errors.csv, band_*.csv,
#    fig3.gp and summary.json without its timing keys; all sorted by line, so the order in which
#    cases finished does not matter.
# 2. Resume across engines (unless RESUME_CHECK=0): the threaded log cut to its first half,
#    completed by sailprop-mpi --resume, gives the same results again and no case twice.
# Run-time columns are the only expected difference (docs/mpi.md). Exit status 1 on a difference.
set -euo pipefail
sailprop=$1 sailprop_mpi=$2 sweep=$3 work=$4 np=${5:-3}
mpirun=("${MPIRUN:-mpirun}" --allow-run-as-root --oversubscribe -np "$np")
rm -rf "$work"
mkdir -p "$work"

timed() {  # timed LABEL CMD...: runs CMD, logs to WORK/LABEL.log, prints its wall time
  local label=$1 t0 us rc=0
  shift
  t0=${EPOCHREALTIME/./}
  "$@" >"$work/$label.log" 2>&1 || rc=$?
  us=$((${EPOCHREALTIME/./} - t0))
  printf 'compare_mpi: %-8s %4d.%01d s (exit %d)\n' "$label" $((us / 1000000)) $((us % 1000000 / 100000)) "$rc"
  if ((rc != 0)); then
    tail -n 30 "$work/$label.log"
    return 1
  fi
}

# Each file of a results directory in a comparable form: timing removed, lines sorted.
normalise() {
  local dir=$1 out=$2 f
  mkdir -p "$out"
  # cases.csv: run_time_s is the second-to-last column (grid_altitude_km follows it).
  sed -E 's/,[^,]*(,[^,]*)$/\1/' "$dir/cases.csv" | LC_ALL=C sort >"$out/cases.csv"
  sed -E 's/,"run_time_s":[^,}]*//' "$dir/cases.jsonl" | LC_ALL=C sort >"$out/cases.jsonl"
  grep -vE '"(wall_time_s|mean_run_time_s)":' "$dir/summary.json" | sed -E 's/,$//' >"$out/summary.json"
  for f in "$dir"/errors.csv "$dir"/band_*.csv "$dir"/fig3.gp "$dir"/fig3.svg; do
    [[ -f $f ]] && LC_ALL=C sort "$f" >"$out/$(basename "$f")"
  done
  return 0
}

compare() {  # compare LABEL DIR_A DIR_B
  local label=$1
  normalise "$2" "$work/norm-$label-a"
  normalise "$3" "$work/norm-$label-b"
  if ! diff -r "$work/norm-$label-a" "$work/norm-$label-b" >"$work/diff-$label.txt"; then
    echo "compare_mpi: FAIL: $label: results differ ($2 vs $3):"
    head -n 40 "$work/diff-$label.txt"
    return 1
  fi
  echo "compare_mpi: $label: identical apart from run times ($(($(wc -l <"$2/cases.csv") - 1)) cases," \
    "$(ls "$work/norm-$label-a" | wc -l) files)"
}

timed threads "$sailprop" --log-level warn sweep "$sweep" -j "$(nproc)" -o "$work/threads"
timed mpi "${mpirun[@]}" "$sailprop_mpi" --log-level warn "$sweep" -o "$work/mpi"
compare threads-vs-mpi "$work/threads" "$work/mpi"

[[ ${RESUME_CHECK:-1} == 0 ]] && exit 0
# Resume: half the threaded log (in its finishing order), the rest from the MPI ranks.
mkdir -p "$work/resumed"
cp "$work/threads/sweep.json" "$work/resumed/"
total=$(wc -l <"$work/threads/cases.jsonl")
head -n $((total / 2)) "$work/threads/cases.jsonl" >"$work/resumed/cases.jsonl"
timed resume "${mpirun[@]}" "$sailprop_mpi" --log-level warn "$sweep" --resume -o "$work/resumed"
grep -q "($((total / 2)) before, $((total - total / 2)) now, 0 failed)" "$work/resume.log" || {
  echo "compare_mpi: FAIL: resume did not run exactly the missing cases:"
  grep "cases done" "$work/resume.log" || tail -n 20 "$work/resume.log"
  exit 1
}
dups=$(grep -o '"id":"[^"]*"' "$work/resumed/cases.jsonl" | LC_ALL=C sort | uniq -d | wc -l)
if ((dups != 0)); then
  echo "compare_mpi: FAIL: $dups case(s) twice in the resumed cases.jsonl"
  exit 1
fi
compare threads-vs-resumed "$work/threads" "$work/resumed"
