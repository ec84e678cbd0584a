#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The tuner's own time per experiment run, dtf's (dtf_bench_tuning) and irace 3.5's (bench/irace/own-time.R)
# on this machine in the same run, with the same in-process target, each target's own time subtracted
# -> bench/results/tuning.txt. Installs Debian's r-cran-irace when it is missing (a large install).
#
#   bash bench/tuning/run.sh [RUNS] [BUDGET]    (default 5 runs of budget 2000)
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
source bench/irace/irace.sh
runs=${1:-5}
budget=${2:-2000}
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_tuning >/dev/null
irace_ensure
tuning() {
    bench_header "bash bench/tuning/run.sh $runs $budget" "$(irace_versions)"
    echo "## irace, in-process R target (bench/irace/own-time.R)"
    local irace
    irace=$(Rscript bench/irace/own-time.R bench/irace/parameters.txt bench/irace/instances.txt "$budget" "$runs")
    echo "$irace" | sed 's/^/# /'
    echo "## dtf"
    build/release/bench/dtf_bench_tuning --runs "$runs" --budget "$budget" \
        --irace-us "$(echo "$irace" | sed -n 's/^MEDIAN //p')"
}
bench_run bench/results/tuning.txt tuning
