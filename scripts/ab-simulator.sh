#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Compares the simulator of the working tree (B) with that of a git revision (A, default HEAD), in one
# process: bench/ab/Compare.cpp alternates their simulations and reports the paired time ratio, and
# whether both give bit-identical runs. For changes too small to see across runs on a shared machine.
# With --workload the runs are the experiments of real designs (bench/workload/design-workload.json)
# instead of the random-walk test controller (DTF_WORKLOAD=FILE for another workload).
#
#   scripts/ab-simulator.sh [--workload] [REVISION] [SIMULATIONS] [> bench/results/simulation-ab-NAME.txt]
set -euo pipefail
cd "$(dirname "$0")/.."
source bench/header.sh
command="bash scripts/ab-simulator.sh $*"
workload=""
if [ "${1:-}" = "--workload" ]; then
  workload="${DTF_WORKLOAD:-bench/workload/design-workload.json}"
  shift
fi
revision=${1:-HEAD}
simulations=${2:-40}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/base" "$work/A" "$work/B"
# The simulator, from the revisions that have it the base library below it, and the FSM string reader
# (for the workload's controllers).
git archive "$revision" sim core/control/FsmString.h core/control/FsmString.cpp \
  $(git ls-tree --name-only "$revision" base) | tar -x -C "$work/base"
# As CMake builds dtf_sim (sim/CMakeLists.txt): the same code generation on both sides.
flags=(-std=c++20 -O3 -DNDEBUG -Wall -Wextra -Werror -fno-math-errno -ffp-contract=off -DB2_SHARED)
compile() { # tree side: the tree's sim/ and the run, with namespace dtf renamed to dtf<side>
  local tree=$1 side=$2 pids=() pid
  for source in "$tree"/sim/*.cpp "$tree"/sim/*/*.cpp $(ls "$tree"/base/*.cpp 2>/dev/null) \
    "$tree"/core/control/FsmString.cpp bench/ab/SimulatorRun.cpp bench/workload/WorkloadRun.cpp; do
    local object
    object="$work/$side/$(echo "${source#"$tree"/}" | tr / _).o"
    # The tree's own headers first; bench/ comes from the working tree.
    g++ "${flags[@]}" -Ddtf="dtf$side" -DAB_NAMESPACE="dtf$side" -I"$tree" -I. -c "$source" -o "$object" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do
    wait "$pid" || { echo "ab-simulator: compiling the $side side failed" >&2; exit 1; }
  done
}
compile "$work/base" A
compile . B
# Both trees may define Box2D's b2Timer (sim/physics/PhysicsWorld.cpp), the only symbols outside namespace
# dtf: A's copies are made local, so B's serve both and any other clash is still an error.
for object in "$work"/A/*.o; do
  objcopy --localize-symbol=_ZN7b2TimerC1Ev --localize-symbol=_ZN7b2TimerC2Ev \
    --localize-symbol=_ZN7b2Timer5ResetEv --localize-symbol=_ZNK7b2Timer15GetMillisecondsEv "$object"
done
g++ "${flags[@]}" bench/ab/Compare.cpp "$work"/A/*.o "$work"/B/*.o -lbox2d -o "$work/ab-compare"
bench_header "$command"
echo "A = $revision ($(git rev-parse --short "$revision")), B = working tree"
if [ -n "$workload" ]; then
  "$work/ab-compare" --workload "$workload"
else
  "$work/ab-compare" "$simulations"
fi
