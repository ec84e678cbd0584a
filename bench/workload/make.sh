#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Rebuilds design-workload.json: four seeded quick designs (DTF-MO of AB, CD and DE, DTF-2SO of AB; about
# an hour on two cores with the simulator as it was when the workload was made), then 75 experiments sampled evenly from each one's
# race logs. Only needed when the workload itself should change: the point of a fixed workload is that every
# later change is measured on the same experiments.
#
#   bash bench/workload/make.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --preset release >/dev/null && cmake --build --preset release --target dtf dtf_bench_workload >/dev/null
dtf=build/release/app/dtf
work=build/workload-designs
mkdir -p "$work"
design() { # method mission
  local out="$work/$1-$2"
  if [ -d "$out" ]; then # begun: resumed (a finished run returns at once)
    "$dtf" design --resume "$out" --threads 2 --quiet
  else
    "$dtf" design --mission "missions/$2.json" --method "$1" --iterations 4 --budget 2500 --seed 1 --threads 2 --out "$out" --quiet
  fi
}
design mo AB
design mo CD
design mo DE
design 2so AB
build/release/bench/dtf_bench_workload --extract bench/workload/design-workload.json --per-design 75 \
  "$work/mo-AB" "$work/mo-CD" "$work/mo-DE" "$work/2so-AB"
