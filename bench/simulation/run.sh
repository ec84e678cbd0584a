#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The simulator benchmark (dtf_bench_simulation) -> bench/results/simulation.txt.
#
#   bash bench/simulation/run.sh [RUNS]        (RUNS: simulations per measurement, default 21)
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
runs=${1:-21}
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_simulation >/dev/null
simulation() {
    bench_header "bash bench/simulation/run.sh $runs"
    build/release/bench/dtf_bench_simulation --runs "$runs"
}
bench_run bench/results/simulation.txt simulation
