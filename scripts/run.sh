#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sets up (Debian packages), builds the release preset and starts the program:
#   bash scripts/run.sh                      # the desktop program, dtf-studio, on the bundled missions
#   bash scripts/run.sh simulate --seed 7    # any dtf command line
# Without a display (no DISPLAY or WAYLAND_DISPLAY, as on a server), dtf-studio runs under Xvfb, saves a
# screenshot of its window to build/dtf-studio.png and exits.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" >/dev/null
if [ $# -gt 0 ]; then
  exec ./build/release/app/dtf "$@"
fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/release/app/dtf-studio --missions missions
fi
echo "run: no display here; starting dtf-studio under Xvfb and saving a screenshot of it" >&2
QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1400x900x24" \
  ./build/release/app/dtf-studio --missions missions --size 1360x860 --screenshot build/dtf-studio.png \
  missions/AB.json
