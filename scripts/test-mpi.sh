#!/usr/bin/env bash
# CI stage (run by .ci/run when present; runnable by hand): the MPI sweep runner.
# Installs Open MPI if missing, builds sailprop and sailprop-mpi into build-mpi/ (Release,
# -DSAILFORCE_WITH_MPI=ON), then runs share/sweeps/quick.toml both single-process and under
# `mpirun -np 3` (a coordinator and two workers) and fails if the result sets differ
# (tests/sweep/compare_mpi.sh: everything but the run-time columns, sorted). Resuming across
# the engines is checked on tests/sweep/tiny-mpi.toml (seconds; on quick.toml it would add
# half a sweep of gridded cases).
#   BUILD_DIR=build-x scripts/test-mpi.sh       another build directory
#   SWEEP=path/to/sweep.toml scripts/test-mpi.sh another sweep
#   NP=4 scripts/test-mpi.sh                    another number of ranks
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$SECONDS

# The base toolchain and libraries are scripts/setup.sh's; only MPI is added here.
# shellcheck source=scripts/lib/apt.sh
source scripts/lib/apt.sh
ensure_packages test-mpi libopenmpi-dev openmpi-bin

BUILD_DIR="${BUILD_DIR:-build-mpi}"
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSAILFORCE_WITH_MPI=ON >/dev/null
# Only what the comparison runs (the test suite is scripts/test.sh's); sailprop brings the plugins.
cmake --build "$BUILD_DIR" -j"$(nproc)" --target sailprop sailprop-mpi
echo "test-mpi: built in $((SECONDS - t0)) s"

SWEEP="${SWEEP:-share/sweeps/quick.toml}"
if [[ $SWEEP == share/sweeps/quick.toml ]] &&
  ! "$BUILD_DIR/bin/sailprop" plugins --json | grep -q '"prp.gridded"'; then
  # quick.toml's reference is the gridded model; until plugins/prp_gridded is built, compare
  # the engines on the same grid with the optical model as reference.
  echo "test-mpi: WARNING: model prp.gridded not built; using tests/sweep/quick-optical.toml instead"
  SWEEP=tests/sweep/quick-optical.toml
fi
echo "test-mpi: $SWEEP, threads vs mpirun -np ${NP:-3}"
RESUME_CHECK=0 bash tests/sweep/compare_mpi.sh "$BUILD_DIR/bin/sailprop" "$BUILD_DIR/bin/sailprop-mpi" "$SWEEP" \
  "$BUILD_DIR/test-mpi" "${NP:-3}"
echo "test-mpi: tests/sweep/tiny-mpi.toml, threads vs mpirun -np ${NP:-3}, and resume across the two"
bash tests/sweep/compare_mpi.sh "$BUILD_DIR/bin/sailprop" "$BUILD_DIR/bin/sailprop-mpi" tests/sweep/tiny-mpi.toml \
  "$BUILD_DIR/test-mpi-tiny" "${NP:-3}"
echo "test-mpi: passed in $((SECONDS - t0)) s"
