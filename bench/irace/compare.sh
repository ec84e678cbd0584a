#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Side by side with the real irace 3.5 (Debian r-cran-irace; installed here when missing, a large
# install): the same scenario (bench/irace/: parameter file, target runner, 10 instances, budget) for
# `irace` and `dtf tune`, over SEEDS tuner seeds. For each: the mean cost of the final best configuration
# on 100 fresh (instance, seed) pairs, and the tuner's own CPU time per experiment (the target runs are
# child processes and not counted; for irace, R's start-up and package loading are subtracted).
#
#   bash bench/irace/compare.sh [SEEDS] [BUDGET]
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
source bench/header.sh
source bench/irace/irace.sh
seeds="${1:-10}"
budget="${2:-2000}"
bash scripts/setup.sh
cmake --preset release >/dev/null && cmake --build --preset release --target dtf dtf_bench_tuning >/dev/null
irace_ensure
dtf="$PWD/build/release/app/dtf"
work="$PWD/build/irace-compare"
rm -rf "$work" && mkdir -p "$work"
cp bench/irace/parameters.txt bench/irace/instances.txt bench/irace/target-runner bench/irace/scenario.txt "$work/"

compare() {
  cd "$work"
  bench_header "bash bench/irace/compare.sh $seeds $budget" "$(irace_versions)"

  # R's own start-up and loading of irace, to subtract from its CPU time.
  rbase=$(Rscript -e 'suppressMessages(library(irace)); p <- proc.time(); cat(p[["user.self"]] + p[["sys.self"]])')

  printf "# irace 3.5 against dtf tune: %s seeds, budget %s, bench/irace/ scenario (d = 6), one target run at a time\n" "$seeds" "$budget"
  printf "# held-out: mean cost of the final best on 100 fresh (instance, seed) pairs (lower is better)\n"
  printf "# overhead: the tuner's own CPU time per experiment, target runs excluded\n\n"
  printf "%5s %14s %14s %14s %14s %11s %11s\n" seed "irace held-out" "dtf held-out" "irace us/exp" "dtf us/exp" "irace exps" "dtf exps"
  rows=()
  for s in $(seq 1 "$seeds"); do
    mkdir -p "irace-$s" "dtf-$s"
    # irace, driven from R so that its own CPU time can be read apart from its children's.
    out=$(Rscript -e "suppressMessages(library(irace))
      s <- readScenario('scenario.txt'); s\$seed <- $s; s\$maxExperiments <- $budget
      s\$execDir <- normalizePath('irace-$s'); s\$logFile <- file.path(s\$execDir, 'irace.Rdata')
      s\$parameterFile <- normalizePath('parameters.txt'); s\$targetRunner <- normalizePath('target-runner')
      s\$trainInstancesFile <- normalizePath('instances.txt')
      s <- checkScenario(s); p <- readParameters(s\$parameterFile)
      invisible(capture.output(elites <- irace(scenario = s, parameters = p)))
      load(s\$logFile)
      best <- removeConfigurationsMetaData(elites[1, , drop = FALSE])
      cat('BEST', buildCommandLine(unlist(best), p\$switches[names(best)]), '\n')
      cat('EXPS', nrow(iraceResults\$experimentLog), '\n')
      t <- proc.time(); cat('CPU', t[['user.self']] + t[['sys.self']], '\n')")
    ibest=$(echo "$out" | sed -n 's/^BEST //p')
    iexps=$(echo "$out" | sed -n 's/^EXPS //p' | tr -d ' ')
    icpu=$(echo "$out" | sed -n 's/^CPU //p' | tr -d ' ')
    iper=$(awk -v c="$icpu" -v b="$rbase" -v n="$iexps" 'BEGIN { printf "%.1f", 1e6 * (c - b) / n }')
    # dtf tune on the very same files.
    json=$("$dtf" tune --scenario scenario.txt --seed "$s" --log "dtf-$s/log" --quiet --json)
    dbest=$(echo "$json" | awk -F'"' '/"commandLine"/ { print $4; exit }')
    dexps=$(echo "$json" | awk -F'[:,]' '/"experiments"/ { gsub(/ /, "", $2); print $2; exit }')
    dcpu=$(echo "$json" | awk -F'[:,]' '/"cpuSecondsSelf"/ { gsub(/ /, "", $2); print $2; exit }')
    dper=$(awk -v c="$dcpu" -v n="$dexps" 'BEGIN { printf "%.1f", 1e6 * c / n }')
    ih=$(irace_heldout "$work" "$ibest"); dh=$(irace_heldout "$work" "$dbest")
    printf "%5s %14s %14s %14s %14s %11s %11s\n" "$s" "$ih" "$dh" "$iper" "$dper" "$iexps" "$dexps"
    rows+=("$ih $dh $iper $dper")
  done
  # The tuners' own work apart from starting processes, both with the same in-process target of the peer
  # formula and its own time subtracted, per experiment run: irace through bench/irace/own-time.R, dtf
  # through dtf_bench_tuning (with its experiment log, as dtf tune runs).
  rpure=$(cd "$root" && Rscript bench/irace/own-time.R bench/irace/parameters.txt bench/irace/instances.txt "$budget" 3 |
    sed -n 's/^MEDIAN //p')
  dpure=$(cd "$root" && ./build/release/bench/dtf_bench_tuning --runs 3 --budget "$budget" |
    awk '/tuner CPU per experiment/ { print $10 }')

  printf '%s\n' "${rows[@]}" | awk -v rpure="$rpure" -v dpure="$dpure" '
    { ih[NR] = $1; dh[NR] = $2; ip[NR] = $3; dp[NR] = $4 }
    function median(a, n,   i, j, t, b) { for (i = 1; i <= n; i++) b[i] = a[i];
      for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (b[j] < b[i]) { t = b[i]; b[i] = b[j]; b[j] = t }
      return n % 2 ? b[(n + 1) / 2] : (b[n / 2] + b[n / 2 + 1]) / 2 }
    END { n = NR
      printf "\nmedian held-out cost  : irace %.4f   dtf %.4f\n", median(ih, n), median(dh, n)
      printf "target: dtf'"'"'s median held-out cost no worse than irace'"'"'s: %s\n", median(dh, n) <= median(ih, n) ? "met" : "NOT met"
      printf "median time outside the target, target runner a process: irace %.1f us   dtf %.1f us per experiment (%.1f %%): mostly starting the process\n",
             median(ip, n), median(dp, n), 100 * median(dp, n) / median(ip, n)
      printf "the tuner'"'"'s own work, the same target in-process, its time subtracted (dtf with its log): irace %.1f us   dtf %.2f us per experiment run\n",
             rpure, dpure
      printf "target: dtf'"'"'s own work under 1 %% of irace'"'"'s: %s (%.2f %%)\n", 100 * dpure / rpure < 1 ? "met" : "NOT met", 100 * dpure / rpure }'
}
bench_run "$root/bench/results/irace-compare.txt" compare
