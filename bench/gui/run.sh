#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The GUI's responsiveness while it designs (event-loop stalls, cancel latency) -> bench/results/gui.txt.
# Run it on a quiet machine: it measures wall time on the GUI thread.
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
cmake --build --preset release --target dtf_bench_gui >/dev/null
gui() {
    bench_header "bash bench/gui/run.sh" "(QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen})"
    QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} ./build/release/bench/dtf_bench_gui
}
bench_run bench/results/gui.txt gui
