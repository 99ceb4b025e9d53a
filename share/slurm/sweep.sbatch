#!/bin/bash
# A sweep on a Slurm cluster with sailprop-mpi (docs/mpi.md):
#   sbatch --nodes=4 share/slurm/sweep.sbatch share/sweeps/paper-fig3.toml results/paper-fig3
# One worker rank per allocated core, plus the coordinator (rank 0), which sleeps between
# messages and so shares a core. Resubmitting the same command after a time-limit kill or a node
# failure completes the sweep: finished cases are in OUTPUT/cases.jsonl and --resume skips them.
#SBATCH --job-name=sailforce-sweep
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=32
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=sailforce-sweep-%j.log
set -euo pipefail
sweep=${1:?usage: sbatch sweep.sbatch SWEEP_FILE [OUTPUT_DIR]}
output=${2:-results/$(basename "$sweep" .toml)}
# sailprop-mpi from PATH (an installed sailforce), or set SAILPROP_MPI.
exe=${SAILPROP_MPI:-sailprop-mpi}
resume=()
[[ -f $output/sweep.json ]] && resume=(--resume)
# The sweep file, its base scenario, plugins and data must be at the same paths on every node
# (a shared file system); the output is written by rank 0 only: prefer a disk where fsync is fast.
# Open MPI started inside an allocation places ranks on the allocated nodes by itself; with
# `srun --mpi=pmix` instead, request one extra task for the coordinator.
mpirun --oversubscribe -np $((SLURM_NTASKS + 1)) "$exe" --log-level warn "$sweep" -o "$output" "${resume[@]}"
