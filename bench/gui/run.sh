#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The GUI's responsiveness while it designs (event-loop stalls, cancel latency) -> bench/results/gui.txt.
# Run it on a quiet machine: it measures wall time on the GUI thread.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --build --preset release --target dtf_bench_gui >/dev/null
out=bench/results/gui.txt
{
    echo "# machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(date -u +%F)"
    echo "# command: bash bench/gui/run.sh   (QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen})"
    QT_QPA_PLATFORM=${QT_QPA_PLATFORM:-offscreen} ./build/release/bench/dtf_bench_gui
} | tee "$out.tmp"
mv "$out.tmp" "$out"
