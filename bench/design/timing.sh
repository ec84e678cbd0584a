#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# How long a design takes on this machine: one DTF-MO design on mission AB at the smoke and quick budgets
# and one DTF-2SO design at the quick budget (wall and CPU time, all cores), and from the time per
# experiment the extrapolated time of the paper's budget (15 iterations x 100,000 experiments) for one
# design and for the whole protocol (12 missions x 10 designs x DTF-MO and DTF-2SO; the manual baseline
# costs only its scoring). About 7 minutes on 2 cores.
#
#   bash bench/design/timing.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf >/dev/null
work=build/bench-design-timing
rm -rf "$work" && mkdir -p "$work"
timing() {
bench_header "bash bench/design/timing.sh"
python3 - "$work" <<'PY'
import os, re, resource, subprocess, sys, time
work = sys.argv[1]
dtf = "build/release/app/dtf"
presets = {  # as core/experiment/ExperimentProtocol.cpp defines them
    "smoke": ["--iterations", "2", "--budget", "300", "--race-iterations", "2", "--estimation-runs", "5", "--score-runs", "5"],
    "quick": ["--iterations", "4", "--budget", "2500"],
}
def design(method, preset):
    out = f"{work}/{method}-{preset}"
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    line = subprocess.run([dtf, "design", "--mission", "missions/AB.json", "--method", method, "--quiet",
                           "--out", out] + presets[preset], check=True, stdout=subprocess.PIPE, text=True).stdout
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    experiments = int(re.search(r"; (\d+) experiments", line).group(1))  # from the design's summary line
    print(f"{method:4s} AB {preset:6s}: {experiments:7d} experiments  {wall:8.1f} s wall  {cpu:8.1f} s cpu  "
          f"({1000 * wall / experiments:.2f} ms wall, {1000 * cpu / experiments:.2f} ms cpu per experiment)")
    return wall / experiments, cpu / experiments, wall
print(f"# {os.cpu_count()} cores; every design on all of them")
design("mo", "smoke")
mo_wall, mo_cpu, mo_quick = design("mo", "quick")
so_wall, so_cpu, so_quick = design("2so", "quick")
paper = 15 * 100_000
def hours(s): return f"{s / 3600:8.1f} h"
print(f"paper budget, one DTF-MO design  : {paper} experiments -> {hours(mo_wall * paper)} wall on this machine "
      f"({hours(mo_cpu * paper)} cpu)")
print(f"paper budget, one DTF-2SO design : {2 * paper} experiments of 60 s -> {hours(so_wall * 2 * paper)} wall "
      f"({hours(so_cpu * 2 * paper)} cpu)")
protocol_wall = 12 * 10 * (mo_wall * paper + so_wall * 2 * paper)
protocol_cpu = 12 * 10 * (mo_cpu * paper + so_cpu * 2 * paper)
print(f"paper protocol (12 x 10 x MO+2SO): {hours(protocol_wall)} wall ({protocol_wall / 86400:.0f} days) on this "
      f"machine, {hours(protocol_cpu)} cpu ({protocol_cpu / 3600 / 100:.1f} h on 100 such cores)")
quick_protocol = 12 * 3 * (mo_quick + so_quick)
print(f"quick protocol (12 x 3 x MO+2SO, the designs above): {hours(quick_protocol)} wall on this machine "
      "(the manual baseline only scores: seconds a design)")
# The speed targets of the design time, against this file's figures before they were set (161.8 s for the quick DTF-MO design of AB).
def verdict(ok): return "met" if ok else "NOT met"
print(f"target: quick DTF-MO of AB <= 161.8 / 3 = 53.9 s wall: {verdict(mo_quick <= 161.8 / 3)} ({mo_quick:.1f} s)")
print(f"target: paper-budget DTF-MO <= 2.5 h wall: {verdict(mo_wall * paper <= 2.5 * 3600)} "
      f"({mo_wall * paper / 3600:.1f} h)")
print(f"target: quick protocol <= 1.2 h wall: {verdict(quick_protocol <= 1.2 * 3600)} ({quick_protocol / 3600:.1f} h)")
PY
}
bench_run bench/results/design-timing.txt timing
