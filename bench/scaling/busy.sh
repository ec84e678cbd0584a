#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# How busy `dtf experiment` keeps this machine: the quick protocol on 2 missions x the 3 racing methods x 2
# designs, with this build and with the commit before designs ran side by side (BEFORE, default 742c194,
# built in build/scaling-before), one after the other. Prints each one's wall and CPU time, the share of
# slot time spent simulating (in-process, this build) and CPU / wall (the OS's count), and checks that
# both give the same results.csv. Writes bench/results/scaling-busy.txt. About 1 h 45 min on 2 cores.
#
#   bash bench/scaling/busy.sh [BEFORE]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
before=${1:-742c194}
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf >/dev/null
old=build/scaling-before
if [[ ! -x "$old/build/app/dtf" ]]; then
  rm -rf "$old" && git worktree prune
  git worktree add --detach "$old" "$before" >/dev/null
  cmake -S "$old" -B "$old/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$old/build" --target dtf >/dev/null
fi
work=build/bench-busy
mkdir -p "$work"
args=(experiment --protocol quick --missions AB,DE --methods mo,2so,2so-seq --designs 2 --missions-dir missions --quiet)
measure() { # label dtf out: runs the experiment under GNU time
  rm -rf "$3"
  /usr/bin/time -f '%e %U %S' -o "$3.time" "$2" "${args[@]}" --out "$3" >"$3.out"
  read -r wall user sys <"$3.time"
  awk -v l="$1" -v w="$wall" -v u="$user" -v s="$sys" \
    'BEGIN {printf "%-28s: %8.1f s wall, %8.1f s CPU, CPU / wall %.2f\n", l, w, u + s, (u + s) / w}'
}
busy() {
  bench_header "bash bench/scaling/busy.sh $before"
  echo "# ${args[*]}"
  measure "before ($before)" "$old/build/app/dtf" "$work/before"
  measure "this build" build/release/app/dtf "$work/now"
  grep '^# slots busy' "$work/now.out" | sed 's/^# /this build, in-process: /'
  python3 - "$work" <<'PY'
import sys
work = sys.argv[1]
def times(name):
    wall, user, sys_ = map(float, open(f"{work}/{name}.time").read().split())
    return wall, (user + sys_) / wall
old_wall, _ = times("before")
new_wall, ratio = times("now")
busy = None
for line in open(f"{work}/now.out"):
    if line.startswith("# slots busy"):
        busy = float(line.split()[3])
same = open(f"{work}/before/results.csv").read() == open(f"{work}/now/results.csv").read()
print("wall time, this build / before: %.3f" % (new_wall / old_wall))
print("target: at least 95 %% of slot time simulating (in-process): %s (%.1f %%)" % ("met" if busy is not None and busy >= 95 else "NOT met", busy or 0))
print("target: CPU / wall at least 1.9 on 2 cores (the OS's count): %s (%.2f)" % ("met" if ratio >= 1.9 else "NOT met", ratio))
change = 100 * (new_wall / old_wall - 1)
print("target: less wall time than before: %s (%.1f %% %s)" % ("met" if new_wall < old_wall else "NOT met", abs(change), "less" if change < 0 else "more"))
print("target: the same results.csv as before: %s" % ("met" if same else "NOT met"))
# The same design does the same simulations on both sides, so its CPU seconds should agree; a design
# that took much more on one side ran while the machine was slower (these machines are shared).
import glob, json, os
drift = []
for f in sorted(glob.glob(f"{work}/now/runs/*/*/*/timing.json")):
    name = os.path.relpath(os.path.dirname(f), f"{work}/now/runs")
    try:
        a = json.load(open(f"{work}/before/runs/{name}/timing.json"))["cpuSeconds"]
        b = json.load(open(f))["cpuSeconds"]
    except (OSError, KeyError, ValueError):
        continue
    if abs(b / a - 1) > 0.05:
        drift.append("%s %.2f" % (name, b / a))
print("designs whose CPU time differs by more than 5 %% between the sides: %d%s" % (len(drift), (" (" + ", ".join(drift) + "): the machine's speed changed during a side, measure again") if drift else ""))
PY
}
bench_run bench/results/scaling-busy.txt busy
