#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sets up (Debian packages), builds and runs the whole test suite: the release build, then the same tests
# under the address and undefined-behaviour sanitizers. `--quick` runs the release build only.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
presets=(release asan)
[ "${1:-}" = "--quick" ] && presets=(release)
for preset in "${presets[@]}"; do
  echo "== $preset: configure and build"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)"
  echo "== $preset: tests"
  ctest --preset "$preset"
done
