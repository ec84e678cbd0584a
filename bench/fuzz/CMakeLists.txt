# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets for the readers of untrusted text. Build them with clang and the whole project
# instrumented (bench/fuzz/run.sh does): -fsanitize=address,undefined,fuzzer-no-link for everything, and
# -fsanitize=fuzzer to link these two.
foreach(target fuzz_mission_reader fuzz_fsm_string)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE dtf_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  dtf_configure_target(${target})
endforeach()
