#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Does a warm start help? Six warm-started DTF-2SO-seq designs of the quick protocol on each of MISSIONS,
# against the cold designs of the same seeds in the twelve-mission experiment COLD (an experiment folder:
# bench/results/twelve-missions put back with dtf experiment --restore), paired by mission and seed
# (dtf_bench_paired). About 25 minutes a mission
# on 2 cores; rerunning continues a killed run, from the designs kept in bench/results/warm-start/ on a new
# machine (--checkpoint keeps them there). Writes bench/results/warm-start.txt.
#
#   bash bench/design/warm-start.sh [COLD] [MISSIONS]     (default build/twelve-missions, EA,BA,CD,AB)
#   bash bench/design/warm-start.sh --checkpoint          keep the finished warm designs
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
cold=${1:-build/twelve-missions}
missions=${2:-EA,BA,CD,AB}
warm=${WARM:-build/warm-start}
archive=bench/results/warm-start
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf dtf_bench_paired >/dev/null
if [[ "${1:-}" == "--checkpoint" ]]; then
    exec build/release/app/dtf experiment --out "$warm" --archive "$archive" --missions-dir missions
fi
if [[ -f "$archive/protocol.json" ]]; then
    build/release/app/dtf experiment --out "$warm" --restore "$archive" --missions-dir missions
fi
nice -n 10 build/release/app/dtf experiment --protocol quick --designs 6 --methods 2so-seq --missions "$missions" \
    --warm-start --out "$warm" --quiet >/dev/null
compare() {
    bench_header "bash bench/design/warm-start.sh $cold $missions" "(A: cold, B: warm start)"
    build/release/bench/dtf_bench_paired 2so-seq "$cold" "$warm"
}
bench_run bench/results/warm-start.txt compare
