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
# killed run leaves the committed result as it was (its partial output stays in FILE.tmp). The local's name is
# one no caller uses: bash scopes dynamically, so a local `out` here hid the caller's `out` from the function.
bench_run() {
    local bench_run_file=$1
    shift
    "$@" | tee "$bench_run_file.tmp"
    mv "$bench_run_file.tmp" "$bench_run_file"
}
