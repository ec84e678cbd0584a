# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sourced by every benchmark script: the two header lines each result file starts with, and an atomic
# write of the result file, so that a killed benchmark leaves the committed result as it was.
#
#   source bench/header.sh
#   bench_header "bash bench/x/run.sh $*" ["(a remark)"]   -> "# machine: ..." and "# command: ..."
#   bench_run bench/results/x.txt some_function            -> its output, also written to the file

bench_header() {
    local cpu
    cpu=$(sed -n 's/^model name[[:space:]]*: *//p' /proc/cpuinfo | head -1)
    echo "# machine: ${cpu:-unknown CPU}, $(nproc) cores, $(date -u +%F)"
    echo "# command: $1${2:+   $2}"
}

# Runs a command (a shell function, usually) with its output on the terminal and in FILE. The caller runs
# under `set -euo pipefail`, so a command that fails ends the script before FILE is replaced: a failed or
# killed run leaves the committed result as it was (its partial output stays in FILE.tmp).
bench_run() {
    local out=$1
    shift
    "$@" | tee "$out.tmp"
    mv "$out.tmp" "$out"
}
