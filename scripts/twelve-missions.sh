#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The twelve missions at the quick protocol with six designs of DTF-MO, DTF-2SO, DTF-2SO-seq and the
# manual baseline (issue 19; bench/results/twelve-missions/ holds its results). Six, not five: with five
# pairs the exact two-sided Wilcoxon signed-rank p cannot go below 2/32 = 0.0625, so no difference could be
# significant at 0.05; with six it can (2/64). About 11 hours on 2 unshared cores (some 3 minutes per racing
# design, 216 of them), design after design; stop it any time and run this again: finished designs are
# skipped and the one begun resumes from its checkpoint.
#
#   bash scripts/twelve-missions.sh [OUT]        (OUT: default build/twelve-missions)
#   bash scripts/twelve-missions.sh --collect OUT
#                                                 copy the results, the median and the cost tables into
#                                                 bench/results/
set -euo pipefail
cd "$(dirname "$0")/.."
dtf=${DTF:-build/release/app/dtf}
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
exec nice -n 10 "$dtf" experiment --protocol quick --designs 6 --methods mo,2so,2so-seq,manual \
    --missions-dir missions --out "$out"
