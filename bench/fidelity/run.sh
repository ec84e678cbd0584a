#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The fidelity check: our simulator against ARGoS3's runs on the same starts
# (bench/fidelity/argos-reference.json), 30 seeds of ours per ARGoS start. Writes
# bench/results/fidelity.txt; extra arguments go to dtf_bench_fidelity (e.g. --physics 10,10,0).
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dtf_bench_fidelity >/dev/null
fidelity() {
  bench_header "bash bench/fidelity/run.sh $*"
  build/release/bench/dtf_bench_fidelity --seeds-per-start 30 "$@" | sed "s|$PWD/||"
}
bench_run bench/results/fidelity.txt fidelity "$@"
