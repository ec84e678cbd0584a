#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Design time at scale (bench/scaling/README.md): the shapes of real designs recorded, a discrete-event model
# of N slots checked against measured runs here, and its projections. Writes bench/results/scaling.txt.
#
#   bash bench/scaling/run.sh
#
# About 45 minutes on 2 cores, most of it recording one race of the paper's budget (kept in
# build/bench-scaling/paper/ and reused by the next run; delete it to record it again).
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf dtf_bench_scaling >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
dtf=build/release/app/dtf
bench=build/release/bench/dtf_bench_scaling
work=build/bench-scaling
mkdir -p "$work"
# The validation experiment: 2 missions x the 3 racing methods x 1 design at the smoke protocol.
designs=(--protocol smoke --missions AB,DE --methods mo,2so,2so-seq --designs 1 --missions-dir missions)
experiment=("${designs[@]}" --quiet)
# MPI's cost per job, as bench/mpi measured it with 2 workers: rank 0's and a worker's.
dispatch=$(sed -n 's/^MPI work per experiment *: rank 0 \([0-9.]*\) us.*/\1/p' bench/results/mpi.txt | tail -1)
worker=$(sed -n 's/^MPI work per experiment *: rank 0 [0-9.]* us + worker \([0-9.]*\) us.*/\1/p' bench/results/mpi.txt | tail -1)
wall() { # command...: runs it, prints its wall seconds
  local t0 t1 ms
  t0=$(date +%s%N)
  "$@" >/dev/null
  t1=$(date +%s%N)
  ms=$(((t1 - t0) / 1000000))
  printf '%d.%03d\n' $((ms / 1000)) $((ms % 1000))
}
scaling() {
  bench_header "bash bench/scaling/run.sh"
  echo "## the validation designs alone, recorded (2 threads)"
  "$bench" record --out "$work/smoke" --threads 2 "${designs[@]}" | sed 's/^/  /'
  echo "## measured here against the model of the recorded designs"
  local t1 t2 m2 m3
  rm -rf "$work"/exp-*
  t1=$(wall "$dtf" experiment "${experiment[@]}" --threads 1 --out "$work/exp-1")
  t2=$(wall "$dtf" experiment "${experiment[@]}" --threads 2 --out "$work/exp-2")
  m2=$(wall mpirun -np 2 "$dtf" experiment "${experiment[@]}" --threads 1 --out "$work/exp-mpi2")
  m3=$(wall mpirun -np 3 --oversubscribe "$dtf" experiment "${experiment[@]}" --threads 1 --out "$work/exp-mpi3")
  echo "# threads (1, 2):"
  "$bench" model --slots 1,2 --measured "$t1,$t2" -- "$work"/smoke/*.json
  echo "# MPI, 2 and 3 ranks (1 and 2 workers; rank 0 ${dispatch} us and a worker ${worker} us per job):"
  "$bench" model --slots 1,2 --job-overhead-us "$worker" --dispatch-us "$dispatch" --measured "$m2,$m3" -- \
    "$work"/smoke/*.json
  python3 - "$t1" "$t2" "$m2" "$m3" "$work" "$bench" "$worker" "$dispatch" <<'PY'
import glob, re, subprocess, sys
t1, t2, m2, m3 = map(float, sys.argv[1:5])
work, bench, worker, dispatch = sys.argv[5:9]
traces = sorted(glob.glob(work + "/smoke/*.json"))
def model(slots, mpi):
    extra = ["--job-overhead-us", worker, "--dispatch-us", dispatch] if mpi else []
    out = subprocess.run([bench, "model", "--slots", str(slots)] + extra + ["--"] + traces,
                         capture_output=True, text=True, check=True).stdout
    return float(re.search(r"slots: +([0-9.]+) s wall", out).group(1))
errors = [abs(model(1, False) - t1) / t1, abs(model(2, False) - t2) / t2,
          abs(model(1, True) - m2) / m2, abs(model(2, True) - m3) / m3]
worst = 100 * max(errors)
print("target: the model within 10 %% of every measured run: %s (worst %.1f %%)" % ("met" if worst <= 10 else "NOT met", worst))
PY
  echo "## one race iteration of the paper's budget (DTF-MO on AB, design 1), recorded (2 threads)"
  if [[ ! -f "$work/paper/AB-mo-1.json" ]]; then
    "$bench" record --out "$work/paper" --threads 2 --protocol paper --missions AB --methods mo --designs 1 \
      --iterations 1 >/dev/null
  fi
  echo "## projections"
  "$bench" project --paper "$work/paper/AB-mo-1.json" --smoke "$(ls "$work"/smoke/*.json | paste -sd,)" \
    --job-overhead-us "$worker" --dispatch-us "$dispatch"
}
bench_run bench/results/scaling.txt scaling
