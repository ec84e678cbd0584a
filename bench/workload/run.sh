#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the design workload (dtf_bench_workload) and writes bench/results/design-workload.txt.
#
#   bash bench/workload/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_workload >/dev/null
out=bench/results/design-workload.txt
{
  echo "# machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(date -u +%F)"
  echo "# command: bash bench/workload/run.sh"
  build/release/bench/dtf_bench_workload | sed "s|$PWD/||"
} | tee "$out.tmp"
mv "$out.tmp" "$out"
