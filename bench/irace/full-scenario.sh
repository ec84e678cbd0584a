#!/usr/bin/env bash
# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# irace 3.5 and dtf tune on scenario-full.txt (the peer scenario with a forbidden file, two initial
# configurations and test instances), each over SEEDS seeds: whether any forbidden configuration ran,
# whether the initial configurations ran first, the final best's held-out cost (mean on the same 100 fresh
# (instance, seed) pairs for both tuners: each tuner's own test phase draws its own test seeds, whose
# shared noise would swamp the comparison), and the testing phase as each prints it (the last seed's).
# Installs Debian's r-cran-irace when missing.
# -> bench/results/irace-full-scenario.txt
#
#   bash bench/irace/full-scenario.sh [SEEDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
source bench/header.sh
source bench/irace/irace.sh
seeds=${1:-5}
cmake --preset release >/dev/null && cmake --build --preset release --target dtf >/dev/null
irace_ensure
work=$root/build/irace-full-scenario
rm -rf "$work" && mkdir -p "$work"
cp bench/irace/{parameters.txt,instances.txt,target-runner,forbidden.txt,configurations.txt,test-instances.txt,scenario-full.txt} "$work/"

# Per run: "forbidden <n>", "first <id> <id>", "best <command line>".
irace_run() { # seed
  (cd "$work" && mkdir -p "irace-$1" && Rscript -e "suppressMessages(library(irace))
    s <- readScenario('scenario-full.txt'); s\$seed <- $1; s\$execDir <- normalizePath('irace-$1')
    s\$logFile <- file.path(s\$execDir, 'irace.Rdata')
    for (f in c('parameterFile', 'targetRunner', 'trainInstancesFile', 'forbiddenFile', 'configurationsFile',
                'testInstancesFile')) s[[f]] <- normalizePath(s[[f]])
    s <- checkScenario(s)
    out <- capture.output(irace.main(scenario = s))
    writeLines(out, file.path(s\$execDir, 'stdout.txt'))
    load(s\$logFile)
    log <- iraceResults\$experimentLog; confs <- iraceResults\$allConfigurations
    ran <- confs[confs\$.ID. %in% unique(log[, 'configuration']), ]
    cat('forbidden', sum(ran\$algo == 'exploration' & !is.na(ran\$rwm) & ran\$rwm > 60), '\n')
    cat('first', log[1, 'configuration'], log[2, 'configuration'], '\n')
    elites <- iraceResults\$allElites[[length(iraceResults\$allElites)]]
    best <- removeConfigurationsMetaData(confs[confs\$.ID. == elites[1], , drop = FALSE])
    cat('best', buildCommandLine(unlist(best), iraceResults\$parameters\$switches[names(best)]), '\n')")
}
dtf_run() { # seed
  local json
  json=$(cd "$work" && "$root/build/release/app/dtf" tune --scenario scenario-full.txt --seed "$1" \
    --log "dtf-$1.log" --quiet --json)
  (cd "$work" && "$root/build/release/app/dtf" tune --scenario scenario-full.txt --seed "$1" \
    --log "dtf-$1.text.log" --quiet >"dtf-$1.stdout.txt")
  python3 - "$work/dtf-$1.log" "$json" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
bad = 0
for r in rows:
    w = r.get("switches", "").split()
    if "exploration" in w and int(w[w.index("--rwm") + 1]) > 60:
        bad += 1
print("forbidden", bad)
print("first", rows[0]["configuration"], rows[1]["configuration"])
print("best", json.loads(sys.argv[2])["elites"][0]["commandLine"])
PY
}

full() {
  bench_header "bash bench/irace/full-scenario.sh $seeds" "$(irace_versions)"
  echo "# scenario-full.txt: forbiddenFile (exploration with rwm > 60), configurationsFile (2 rows, the first the"
  echo "# optimum), testInstancesFile (3 instances), testNbElites 2; budget 2000"
  printf "%5s %12s %12s %12s %12s %16s %16s\n" seed "irace forb." "dtf forb." "irace first" "dtf first" \
    "irace held-out" "dtf held-out"
  local ok=1
  for s in $(seq 1 "$seeds"); do
    local i d
    i=$(irace_run "$s"); d=$(dtf_run "$s")
    local fi fd
    fi=$(echo "$i" | awk '/^forbidden/ { print $2 }'); fd=$(echo "$d" | awk '/^forbidden/ { print $2 }')
    printf "%5s %12s %12s %12s %12s %16s %16s\n" "$s" "$fi" "$fd" \
      "$(echo "$i" | awk '/^first/ { print $2 "," $3 }')" "$(echo "$d" | awk '/^first/ { print $2 "," $3 }')" \
      "$(irace_heldout "$work" "$(echo "$i" | sed -n 's/^best //p')")" \
      "$(irace_heldout "$work" "$(echo "$d" | sed -n 's/^best //p')")"
    [ "$fd" = 0 ] && echo "$d" | grep -q '^first 1 2' || ok=0
  done
  echo
  echo "## irace's testing phase, seed $seeds"
  sed -n '/^# Testing of elite configurations/,$p' "$work/irace-$seeds/stdout.txt"
  echo "## dtf's testing phase, seed $seeds"
  sed -n '/^# Testing of elite configurations/,$p' "$work/dtf-$seeds.stdout.txt"
  echo
  if [ $ok = 1 ]; then
    echo "target: dtf runs no forbidden configuration and races the initial ones first: met"
  else
    echo "target: dtf runs no forbidden configuration and races the initial ones first: NOT met"
  fi
}
bench_run bench/results/irace-full-scenario.txt full
