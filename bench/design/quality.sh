#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Do designs work? The `quick` protocol on missions AB, CD and DE (3 designs each of DTF-MO, DTF-2SO and
# the manual baseline, every design scored on 10 fresh seeds), then the table of median L2 and the check
# that DTF-2SO and DTF-MO each beat the manual baseline's median on at least two of the three.
# About 55 minutes on 2 cores. Writes bench/results/design-quick.txt. Rerunning continues a killed run; `rm -rf build/bench-quick` starts over.
#
#   bash bench/design/quality.sh [MISSIONS]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
missions="${1:-AB,CD,DE}"
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf >/dev/null
out=build/bench-quick
start=$(date +%s)
quality() {
bench_header "bash bench/design/quality.sh $missions"
build/release/app/dtf experiment --protocol quick --missions "$missions" --out "$out" --quiet
echo "# wall time of this run: $(( $(date +%s) - start )) s on $(nproc) cores"
python3 - "$out/results.json" <<'PY'
import json, statistics, sys
r = json.load(open(sys.argv[1]))
l2 = {}
for d in r["designs"]:
    l2.setdefault(d["mission"], {}).setdefault(d["method"], []).append(d["score"]["l2"])
for method in ("mo", "2so"):
    wins = [m for m in l2 if statistics.median(l2[m][method]) < statistics.median(l2[m]["manual"])]
    print(f"{method}: lower median L2 than manual on {len(wins)} of {len(l2)} missions ({', '.join(sorted(wins))})"
          f" -> {'met' if len(wins) >= 2 else 'NOT met'} (target: at least 2)")
PY
}
bench_run bench/results/design-quick.txt quality
