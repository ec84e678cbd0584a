#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Rebuilds the screenshots in docs/: the real window under Xvfb (X11, 24-bit colour), as a user sees it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target dtf-studio-screenshots dtf dtf-figures >/dev/null
mkdir -p docs
# The figures come from a smoke experiment on AB and DE (a few minutes the first time; kept in build/).
experiment=build/screenshots-experiment
./build/release/app/dtf experiment --protocol smoke --missions AB,DE --designs 3 --out "$experiment" --quiet
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs "$experiment"
# docs/figures/ holds the figures of the twelve-mission experiment (its committed designs, which open as
# they are), else the smoke experiment's.
twelve=${TWELVE:-bench/results/twelve-missions}
results=$experiment
[[ -d "$twelve/runs" ]] && results=$twelve
./build/release/app/dtf figures --results "$results" --out docs/figures --format png,svg,pdf --png-size 1200x800
# The state diagrams of the controllers kept in docs/controllers/, the run list with a failed and an edited
# run, and the figures of the runs.
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --controllers
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --runs
# A mission of one's own: the arena editor on missions/examples/WG.json, and the replay of a smoke design on it.
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --own-mission
# The design settings as a first start shows them (the recommended method chosen).
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --first-start
# The replays of EA and BA in the twelve-mission experiment (our method's from the warm-started designs),
# its designs in the run list, and the question about unsaved edits, when it is here.
if [[ -d "$twelve/runs" ]]; then
    warm=${WARM:-bench/results/warm-start}
    QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --replays "$twelve" \
        $([[ -d "$warm/runs" ]] && echo "$warm")
    QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" ./build/release/app/dtf-studio-screenshots docs --committed "$twelve/runs"
fi
