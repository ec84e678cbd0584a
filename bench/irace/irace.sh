# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sourced by the benchmarks that run the real irace (bench/irace/compare.sh, bench/irace/full-scenario.sh,
# bench/tuning/run.sh): irace installed, the versions for the header, and the held-out cost they compare.

# Installs Debian's r-cran-irace when it is missing (a large install).
irace_ensure() {
    if ! Rscript -e 'library(irace)' >/dev/null 2>&1; then
        apt-get install -y -q r-cran-irace >/dev/null
    fi
}

# "(irace 3.5, Rscript (R) version ...)": the remark on a result file's command line.
irace_versions() {
    echo "(irace $(Rscript -e 'cat(as.character(packageVersion("irace")))'), $(Rscript --version 2>&1 | head -1))"
}

# The mean cost of a command line on 100 fresh (instance, seed) pairs of the peer target, the same pairs
# for every caller and tuner: irace_heldout DIR "--algo ... --mode mid" (DIR holds target-runner).
irace_heldout() {
    local dir=$1 line=$2 sum=0 k c
    for k in $(seq 1 100); do
        c=$(cd "$dir" && ./target-runner 0 0 $((900000 + k)) "inst$(((k % 10) + 1))" $line)
        sum=$(awk -v a="$sum" -v b="$c" 'BEGIN { printf "%.6f", a + b }')
    done
    awk -v s="$sum" 'BEGIN { printf "%.4f", s / 100 }'
}
