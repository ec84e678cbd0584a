#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sets up (Debian packages), builds the release preset and starts the program. Arguments are passed on:
#   bash scripts/run.sh                      # the manual baseline scored on the bundled mission AB
#   bash scripts/run.sh simulate --seed 7    # any dtf command line
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" >/dev/null
if [ $# -eq 0 ]; then
  set -- evaluate --mission missions/AB.json --baseline
fi
exec ./build/release/app/dtf "$@"
