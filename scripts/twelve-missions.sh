#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The twelve missions at the quick protocol with six designs of DTF-MO, DTF-2SO, DTF-2SO-seq and the
# manual baseline (bench/results/twelve-missions/ holds its results). Six, not five: with five
# pairs the exact two-sided Wilcoxon signed-rank p cannot go below 2/32 = 0.0625, so no difference could be
# significant at 0.05; with six it can (2/64). About 8 to 11 hours on 2 unshared cores (2 to 3 minutes per racing
# design, 216 of them), design after design; stop it any time and run this again: finished designs are
# skipped and the one begun resumes from its checkpoint. The run takes more sittings than a machine lives:
# --checkpoint keeps its finished designs in bench/results/twelve-missions/runs/ (dtf experiment --archive,
# to be committed), and a run on a new machine starts from them (dtf experiment --restore).
#
#   bash scripts/twelve-missions.sh [OUT]        (OUT: default build/twelve-missions)
#   bash scripts/twelve-missions.sh --checkpoint OUT
#                                                 keep OUT's finished designs in bench/results/twelve-missions/
#   bash scripts/twelve-missions.sh --collect OUT
#                                                 copy the results, the median and the cost tables into
#                                                 bench/results/twelve-missions/
set -euo pipefail
cd "$(dirname "$0")/.."
dtf=${DTF:-build/release/app/dtf}
archive=bench/results/twelve-missions
if [[ "${1:-}" == "--checkpoint" ]]; then
    exec "$dtf" experiment --out "$2" --archive "$archive" --missions-dir missions
fi
if [[ "${1:-}" == "--collect" ]]; then
    out=$2
    dest=bench/results/twelve-missions
    mkdir -p "$dest"
    cp "$out/results.csv" "$dest/results.csv"
    "$dtf" experiment --protocol quick --designs 6 --methods mo,2so,2so-seq,manual --out "$out" --quiet \
        --report >"$dest/median-table.txt"
    exit 0
fi
out=${1:-build/twelve-missions}
if [[ -f "$archive/protocol.json" ]]; then
    "$dtf" experiment --out "$out" --restore "$archive" --missions-dir missions
fi
exec nice -n 10 "$dtf" experiment --protocol quick --designs 6 --methods mo,2so,2so-seq,manual \
    --missions-dir missions --out "$out"
