#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the design workload (dtf_bench_workload) and writes bench/results/design-workload.txt.
#
#   bash bench/workload/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_workload >/dev/null
workload() {
  bench_header "bash bench/workload/run.sh"
  build/release/bench/dtf_bench_workload | sed "s|$PWD/||"
}
bench_run bench/results/design-workload.txt workload
