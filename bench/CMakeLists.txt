# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(dtf_bench_simulation simulation_benchmark.cpp)
target_link_libraries(dtf_bench_simulation PRIVATE dtf_sim)
dtf_configure_target(dtf_bench_simulation)
