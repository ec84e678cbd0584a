#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Compares the simulator of the working tree (B) with that of a git revision (A, default HEAD), in one
# process: bench/ab/Compare.cpp alternates their simulations and reports the paired time ratio, and
# whether both give bit-identical runs. For changes too small to see across runs on a shared machine.
#
#   scripts/ab-simulator.sh [REVISION] [SIMULATIONS]
set -euo pipefail
cd "$(dirname "$0")/.."
revision=${1:-HEAD}
simulations=${2:-40}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/base" "$work/A" "$work/B"
git archive "$revision" sim | tar -x -C "$work/base"
flags=(-std=c++20 -O3 -DNDEBUG -Wall -Wextra -Werror)
compile() { # tree side: the tree's sim/ and the run, with namespace dtf renamed to dtf<side>
  local tree=$1 side=$2 jobs=0
  for source in "$tree"/sim/*.cpp "$tree"/sim/*/*.cpp bench/ab/SimulatorRun.cpp; do
    local object
    object="$work/$side/$(echo "${source#"$tree"/}" | tr / _).o"
    g++ "${flags[@]}" -Ddtf="dtf$side" -DAB_NAMESPACE="dtf$side" -I"$tree" -c "$source" -o "$object" &
    if (( ++jobs % $(nproc) == 0 )); then wait; fi
  done
  wait
}
compile "$work/base" A
compile . B
# Both trees may define Box2D's b2Timer (sim/physics/PhysicsWorld.cpp): one definition serves both.
g++ "${flags[@]}" bench/ab/Compare.cpp "$work"/A/*.o "$work"/B/*.o -Wl,--allow-multiple-definition -lbox2d \
  -o "$work/ab-compare"
echo "A = $revision ($(git rev-parse --short "$revision")), B = working tree"
"$work/ab-compare" "$simulations"
