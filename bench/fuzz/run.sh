#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the fuzz targets with Debian's clang (libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer)
# and runs each for SECONDS (default 60), starting from the shipped missions and the reference's FSM
# strings -> bench/results/fuzz.txt. Exit status 0 when no target crashed or reported; the findings, if
# any, are in build/fuzz/.
#
#   bash bench/fuzz/run.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
source bench/header.sh
seconds="${1:-60}"
bash scripts/setup.sh
build=build/fuzz
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -fsanitize=fuzzer-no-link"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DDTF_BUILD_FUZZERS=ON -DDTF_BUILD_TESTS=OFF -DDTF_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target fuzz_mission_reader fuzz_fsm_string

# Seed corpora: every shipped mission; the reference's example strings and a few random machines.
mkdir -p "$build/corpus/mission" "$build/corpus/fsm"
cp missions/*.json "$build/corpus/mission/"
printf '%s' "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1.0 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 --n1x1 0 --c1x1 1 --p1x1 1" >"$build/corpus/fsm/chocolate"
printf '%s' "--nstates 2 --s0 8 --vel0 1.0 --cle0 4 --clr0 6 --n0 1 --n0x0 0 --c0x0 7 --p0x0 0.6 --l0x0 2 --s1 8 --vel1 1.0 --cle1 6 --clr1 2 --n1 4 --n1x0 0 --c1x0 5 --p1x0 0.29 --n1x1 0 --c1x1 2 --p1x1 0.66 --n1x2 0 --c1x2 1 --p1x2 0.51 --n1x3 0 --c1x3 3 --p1x3 4 --w1x3 4.44" >"$build/corpus/fsm/aggregation"
printf '%s' "--nstates 1 --s0 1 --cle0 4" >"$build/corpus/fsm/placeholder"

fuzz() {
  bench_header "bash bench/fuzz/run.sh $seconds" "($(clang++ --version | head -1 | sed 's/ version//'), libFuzzer, ASan + UBSan)"
  local failed=()
  for target in fuzz_mission_reader fuzz_fsm_string; do
    corpus="$build/corpus/mission"
    [ "$target" = fuzz_fsm_string ] && corpus="$build/corpus/fsm"
    echo "== $target for ${seconds} s"
    # A target that finds a crash, a sanitizer report or an input refused without a message exits non-zero.
    if ! (cd "$build" && "./bench/fuzz/$target" -max_total_time="$seconds" -max_len=65536 -print_final_stats=1 \
          -artifact_prefix="./$target-" "../../$corpus" 2>"$target.log"); then
      failed+=("$target")
      echo "$target: FAILED, see $build/$target.log"
    fi
    grep -E "^(#[0-9]+|stat::number_of_executed_units|stat::peak_rss_mb)" "$build/$target.log" | tail -3
  done
  if [ ${#failed[@]} -eq 0 ]; then
    echo "target: no crash, no sanitizer report, no input refused without a message: met"
  else
    echo "target: no crash, no sanitizer report, no input refused without a message: NOT met (${failed[*]})"
  fi
}
bench_run bench/results/fuzz.txt fuzz
grep -q ': met$' bench/results/fuzz.txt
