#!/usr/bin/env bash
# Scaling of sailprop-mpi on this machine: the same sweep with 1 and with 2 worker ranks (plus
# the coordinator), one after the other, and the ratio of their wall times (docs/mpi.md).
#   scripts/mpi-scaling.sh [SWEEP_FILE]     (default share/sweeps/quick.toml; needs build-mpi/)
#   REPEAT=3 scripts/mpi-scaling.sh ...     alternate 1 and 2 workers 3 times, sum the wall times
#                                           (on a shared machine, drifting load then hits both)
# Also prints the per-case cost and the message volume per case, the inputs of the N-node estimate.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-mpi}"
sweep=${1:-share/sweeps/quick.toml}
work="$BUILD_DIR/mpi-scaling"
rm -rf "$work"
mkdir -p "$work"
declare -A wall=([1]=0 [2]=0) cpu=([1]=0 [2]=0)
# CPU seconds (user + sys) of the ranks, from the rusage of waited-for children: unlike the wall
# time it does not depend on how much of the machine others leave us.
child_cpu_us() { awk '{ printf "%.0f", ($14 + $15 + $16 + $17) * 1e6 / '"$(getconf CLK_TCK)"' }' /proc/$$/stat; }
for ((rep = 1; rep <= ${REPEAT:-1}; rep++)); do
for workers in 1 2; do
  # Other work on the machine distorts the ratio: its load is printed beside each run.
  read -r load _ </proc/loadavg
  rm -rf "$work/w$workers"
  c0=$(child_cpu_us)
  t0=${EPOCHREALTIME/./}
  # --bind-to none: Open MPI binds ranks to cores only when they fit (-np 2 here, not -np 3);
  # the same placement for both runs.
  mpirun --allow-run-as-root --oversubscribe --bind-to none -np $((workers + 1)) "$BUILD_DIR/bin/sailprop-mpi" --log-level warn \
    "$sweep" -o "$work/w$workers" >"$work/w$workers.log" 2>&1
  us=$((${EPOCHREALTIME/./} - t0))
  c=$(($(child_cpu_us) - c0))
  wall[$workers]=$((wall[$workers] + us))
  cpu[$workers]=$((cpu[$workers] + c))
  printf 'mpi-scaling: %d worker rank(s): %6.2f s wall, %6.2f s CPU (mpirun to exit), load average before %s on %d cores\n' \
    "$workers" "${us}e-6" "${c}e-6" "$load" "$(nproc)"
done
done
awk -v a="${wall[1]}" -v b="${wall[2]}" -v ca="${cpu[1]}" -v cb="${cpu[2]}" 'BEGIN {
  printf "mpi-scaling: wall time ratio T(1 worker) / T(2 workers) = %.2f (ideal 2.00)\n", a / b
  printf "mpi-scaling: CPU time ratio C(2 workers) / C(1 worker) = %.2f (ideal 1.00; above: per-rank start-up)\n", cb / ca }'
# Per case: mean propagation time; bytes on the wire: the index (8 B) out, the result message
# ("C <i> " + the cases.jsonl line) back.
awk -F, 'NR > 1 { t += $NF; n++ } END { printf "mpi-scaling: %d cases, mean run time per case %.2f s\n", n, t / n }' \
  "$work/w2/cases.csv"
awk '{ b += length($0) + 8 + 8; n++ } END { printf "mpi-scaling: %.0f bytes per case on the wire\n", b / n }' \
  "$work/w2/cases.jsonl"
