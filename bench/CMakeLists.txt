# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(dtf_bench_simulation simulation/simulation_benchmark.cpp)
target_link_libraries(dtf_bench_simulation PRIVATE dtf_sim)
dtf_configure_target(dtf_bench_simulation)

add_executable(dtf_bench_tuning tuning/tuning_benchmark.cpp)
target_link_libraries(dtf_bench_tuning PRIVATE dtf_core)
target_compile_definitions(dtf_bench_tuning PRIVATE DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dtf_configure_target(dtf_bench_tuning)

if(TARGET dtf_mpi)
  add_executable(dtf_bench_mpi mpi/mpi_benchmark.cpp)
  target_link_libraries(dtf_bench_mpi PRIVATE dtf_mpi)
  target_compile_definitions(dtf_bench_mpi PRIVATE DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dtf_configure_target(dtf_bench_mpi)
endif()

add_executable(dtf_bench_editor editor/editor_benchmark.cpp)
target_link_libraries(dtf_bench_editor PRIVATE dtf_ui Qt6::Test)
target_compile_definitions(dtf_bench_editor PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf_bench_editor)

add_executable(dtf_bench_fidelity fidelity/fidelity_check.cpp fidelity/SwarmShape.cpp fidelity/ShapeTest.cpp)
target_link_libraries(dtf_bench_fidelity PRIVATE dtf_core)
target_compile_definitions(dtf_bench_fidelity
                           PRIVATE DTF_FIDELITY_REFERENCE="${PROJECT_SOURCE_DIR}/bench/fidelity/argos-reference.json")
dtf_configure_target(dtf_bench_fidelity)

add_executable(dtf_bench_workload workload/workload_benchmark.cpp workload/WorkloadRun.cpp)
target_link_libraries(dtf_bench_workload PRIVATE dtf_core)
target_compile_definitions(dtf_bench_workload
                           PRIVATE DTF_WORKLOAD_FILE="${PROJECT_SOURCE_DIR}/bench/workload/design-workload.json")
dtf_configure_target(dtf_bench_workload)

add_executable(dtf_bench_gui gui/gui_latency_benchmark.cpp)
target_link_libraries(dtf_bench_gui PRIVATE dtf_ui Qt6::Test)
target_compile_definitions(dtf_bench_gui PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf_bench_gui)

add_executable(dtf_bench_paired design/paired_designs.cpp)
target_link_libraries(dtf_bench_paired PRIVATE dtf_core)
dtf_configure_target(dtf_bench_paired)

add_executable(dtf_bench_scaling scaling/scaling_benchmark.cpp scaling/DesignTrace.cpp scaling/SlotModel.cpp)
target_link_libraries(dtf_bench_scaling PRIVATE dtf_core CLI11::CLI11)
dtf_configure_target(dtf_bench_scaling)
