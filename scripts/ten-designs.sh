#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The paper's ten designs per method and mission, at the quick protocol, from one frozen dtf binary
# (DTF, default build/frozen/dtf: copy build/release/app/dtf there once, from a clean commit, and keep it
# for the whole run; every run folder records the commit it was built from). Stages, each resumable and
# each extending the experiment committed under bench/results/ rather than redoing it:
#
#   twelve   the twelve missions, seeds 1 to 10 of DTF-MO, DTF-2SO, DTF-2SO-seq and manual
#            (bench/results/twelve-missions: seeds 1 to 6 are there)
#   warm     the twelve missions, seeds 1 to 10 of DTF-2SO-seq warm-started
#            (bench/results/warm-start: seeds 1 to 6 of EA, BA, CD and AB are there)
#   beyond   missions AD, CE and DB, seeds 1 to 10 of DTF-2SO, of our method (DTF-2SO-seq warm-started)
#            and of manual (bench/results/beyond-twelve, bench/results/warm-start)
#   budget   EA and BA at 4 times the race budget (10,000 experiments a race), seeds 1 to 4 of DTF-2SO
#            and of our method (bench/results/budget-4x, budget-4x-warm)
#   budget10 the same at 10 times (25,000): bench/results/budget-10x, budget-10x-warm
#
#   bash scripts/ten-designs.sh STAGE             run (or go on with) a stage, at nice 10
#   bash scripts/ten-designs.sh --checkpoint      keep every stage's finished designs under bench/results/
#   bash scripts/ten-designs.sh --collect         the tables (text and Markdown) and results.csv
#                                                 (bench/results/twelve-missions/ for the twelve,
#                                                 bench/results/ten-designs/ for all) and the figures
#                                                 (docs/figures/) of what bench/results/ holds, with the
#                                                 current build (build/release)
#
# Each stage works in build/ten-designs/STAGE[-warm] and starts from what bench/results/ holds, so a new
# machine goes on where the last one stopped: restore, run, checkpoint, commit.
set -euo pipefail
cd "$(dirname "$0")/.."
dtf=${DTF:-build/frozen/dtf}
work=build/ten-designs
[[ -x "$dtf" ]] || { echo "ten-designs: no frozen binary at $dtf (copy build/release/app/dtf there)" >&2; exit 2; }

# name: archive folder, work folder, then the experiment's arguments
experiments() {
    case "$1" in
    twelve) echo "twelve-missions twelve --designs 10 --methods mo,2so,2so-seq,manual" ;;
    warm) echo "warm-start warm --designs 10 --methods 2so-seq --warm-start" ;;
    beyond) echo "warm-start warm --designs 10 --methods 2so-seq --warm-start --missions AD,CE,DB"
            echo "beyond-twelve beyond --designs 10 --methods 2so,manual --missions AD,CE,DB" ;;
    budget) echo "budget-4x budget-4x --designs 4 --methods 2so --missions EA,BA --budget 10000"
            echo "budget-4x-warm budget-4x-warm --designs 4 --methods 2so-seq --warm-start --missions EA,BA --budget 10000" ;;
    budget10) echo "budget-10x budget-10x --designs 4 --methods 2so --missions EA,BA --budget 25000"
              echo "budget-10x-warm budget-10x-warm --designs 4 --methods 2so-seq --warm-start --missions EA,BA --budget 25000" ;;
    *) return 1 ;;
    esac
}

run() { # archive, work folder, arguments
    local archive=bench/results/$1 out=$work/$2
    shift 2
    if [[ -f "$archive/protocol.json" ]]; then
        "$dtf" experiment --out "$out" --restore "$archive" --missions-dir missions </dev/null
    fi
    nice -n 10 "$dtf" experiment --protocol quick "$@" --missions-dir missions --out "$out" --quiet </dev/null
}

if [[ "${1:-}" == "--collect" ]]; then
    tables=bench/results/ten-designs
    mkdir -p "$tables"
    r=bench/results
    twelve=AB,BA,CB,BC,CD,DC,EA,AE,BE,EB,DE,ED
    # The twelve missions' table and designs with the committed experiment, cold and warm designs in one;
    # every mission, the three beyond the twelve too, in one table beside it.
    build/release/app/dtf report "$r/twelve-missions" "$r/warm-start" --missions "$twelve" \
        --csv "$r/twelve-missions/results.csv" --markdown "$r/twelve-missions/median-table.md" \
        >"$r/twelve-missions/median-table.txt"
    build/release/app/dtf report "$r/twelve-missions" "$r/warm-start" $([[ -d $r/beyond-twelve ]] && echo "$r/beyond-twelve") \
        --csv "$tables/results.csv" --markdown "$tables/median-table.md" >"$tables/median-table.txt"
    budgets=()
    for b in 4x 10x; do
        [[ -d "$r/budget-$b" ]] && budgets+=("$r/budget-$b")
        [[ -d "$r/budget-$b-warm" ]] && budgets+=("$r/budget-$b-warm")
    done
    if [[ ${#budgets[@]} -gt 0 ]]; then
        build/release/app/dtf report "$r/twelve-missions" "$r/warm-start" "${budgets[@]}" --missions EA,BA \
            >"$tables/budget.txt"
        results=()
        for f in "$r/twelve-missions" "$r/warm-start" "${budgets[@]}"; do results+=(--results "$f"); done
        build/release/app/dtf figures "${results[@]}" --missions EA,BA --out docs/figures/budget \
            --format png,svg,pdf --png-size 1200x800
    fi
    build/release/app/dtf figures --results "$r/twelve-missions" --results "$r/warm-start" \
        $([[ -d $r/beyond-twelve ]] && echo "--results $r/beyond-twelve") --out docs/figures --format png,svg,pdf \
        --png-size 1200x800
    exit 0
fi
if [[ "${1:-}" == "--checkpoint" ]]; then
    for stage in twelve warm beyond budget budget10; do
        while read -r archive out _; do
            [[ -f "$work/$out/protocol.json" ]] &&
                "$dtf" experiment --out "$work/$out" --archive "bench/results/$archive" --missions-dir missions \
                    </dev/null
        done < <(experiments "$stage")
    done
    exit 0
fi
stage=${1:-}
experiments "$stage" >/dev/null || { sed -n '5,29s/^# \{0,1\}//p' "$0" >&2; exit 2; }
# Under autogroup scheduling a nice value weighs only within a session, so a run started with setsid (its
# own session) would take an equal share of the cores from builds beside it: lower the session too.
if (($(ps -o sid= -p $$) == $$)) && [[ -w /proc/self/autogroup ]]; then echo 10 >/proc/self/autogroup; fi
while read -r archive out args; do
    # shellcheck disable=SC2086 # the arguments are words
    run "$archive" "$out" $args
done < <(experiments "$stage")
