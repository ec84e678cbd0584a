#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The MPI benchmark on this machine: 1 and 2 local threads, then 2 and 3 MPI ranks (each run
# also measures the same jobs on local threads, for a ratio within one run). Writes bench/results/mpi.txt.
#
#   bash bench/mpi/run.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
jobs="${1:-120}"
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_mpi >/dev/null
# These machines and CI run as root, which OpenMPI refuses unless both variables say it is meant.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bench=build/release/bench/dtf_bench_mpi
mpi() {
  bench_header "bash bench/mpi/run.sh $jobs"
  echo "## alone"
  "$bench" --jobs "$jobs"
  echo "## mpirun -np 2"
  mpirun -np 2 "$bench" --jobs "$jobs"
  echo "## mpirun -np 3 --oversubscribe (rank 0 sleeps while it waits, so 2 workers share the 2 cores)"
  mpirun -np 3 --oversubscribe "$bench" --jobs "$jobs"
}
bench_run bench/results/mpi.txt mpi
