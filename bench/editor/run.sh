#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The demonstration editor's drag benchmark (dtf_bench_editor), on the offscreen platform and then on X11
# through Xvfb -> bench/results/editor.txt.
#
#   bash bench/editor/run.sh [MOVES]           (MOVES: mouse moves per drag, default 600)
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
moves=${1:-600}
cmake --preset release >/dev/null && cmake --build --preset release --target dtf_bench_editor >/dev/null
editor() {
    bench_header "bash bench/editor/run.sh $moves" "(offscreen platform, then X11 through Xvfb)"
    echo "## QT_QPA_PLATFORM=offscreen"
    QT_QPA_PLATFORM=offscreen build/release/bench/dtf_bench_editor --moves "$moves"
    echo "## QT_QPA_PLATFORM=xcb xvfb-run -a -s '-screen 0 1400x900x24'"
    QT_QPA_PLATFORM=xcb xvfb-run -a -s '-screen 0 1400x900x24' build/release/bench/dtf_bench_editor \
        --moves "$moves"
}
bench_run bench/results/editor.txt editor
