# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
# tests: one QtTest class per file, run by ctest. `ctest --output-on-failure` in the build folder runs them all.
find_package(Threads REQUIRED)

# dtf_add_test(name source [libraries...]): a QtTest executable linked with Qt6::Test and the given
# libraries, registered with ctest under its own name.
function(dtf_add_test name source)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARGN})
  dtf_configure_target(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen TIMEOUT 120)
endfunction()

dtf_add_test(tst_arena sim/tst_arena.cpp dtf_sim)
dtf_add_test(tst_sensors sim/tst_sensors.cpp dtf_sim)
dtf_add_test(tst_motion sim/tst_motion.cpp dtf_sim)
dtf_add_test(tst_determinism sim/tst_determinism.cpp dtf_sim Threads::Threads)
dtf_add_test(tst_recording sim/tst_recording.cpp dtf_sim)
dtf_add_test(tst_modules sim/tst_modules.cpp dtf_sim)

dtf_add_test(tst_controlformats core/tst_controlformats.cpp dtf_core)
dtf_add_test(tst_features core/tst_features.cpp dtf_core)
dtf_add_test(tst_statistics core/tst_statistics.cpp dtf_core)
# The fidelity check's statistics (bench/fidelity), built here too so that they are tested when the
# benchmarks are not built.
dtf_add_test(tst_fidelitystatistics bench/tst_fidelitystatistics.cpp dtf_sim)
target_sources(tst_fidelitystatistics PRIVATE ${PROJECT_SOURCE_DIR}/bench/fidelity/ShapeTest.cpp
                                              ${PROJECT_SOURCE_DIR}/bench/fidelity/SwarmShape.cpp)
dtf_add_test(tst_learning core/tst_learning.cpp dtf_core)
dtf_add_test(tst_tuning core/tst_tuning.cpp dtf_core)
dtf_add_test(tst_tuningreport core/tst_tuningreport.cpp dtf_core)
dtf_add_test(tst_tuningrun core/tst_tuningrun.cpp dtf_core)
target_compile_definitions(tst_tuningrun PRIVATE DTF_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
dtf_add_test(tst_tunescenario core/tst_tunescenario.cpp dtf_core)
# It checks that the docs list the scenario options as the code has them.
target_compile_definitions(tst_tunescenario PRIVATE DTF_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
dtf_add_test(tst_missionfile core/tst_missionfile.cpp dtf_core)
dtf_add_test(tst_evaluation core/tst_evaluation.cpp dtf_core)
dtf_add_test(tst_design core/tst_design.cpp dtf_core)
dtf_add_test(tst_placement core/tst_placement.cpp dtf_core)
dtf_add_test(tst_arenarules core/tst_arenarules.cpp dtf_core)
dtf_add_test(tst_rewardlearning core/tst_rewardlearning.cpp dtf_core)
set_tests_properties(tst_rewardlearning PROPERTIES LABELS slow)
dtf_add_test(tst_mpimessage core/tst_mpimessage.cpp dtf_core)
foreach(t tst_features tst_missionfile tst_evaluation tst_design tst_rewardlearning tst_mpimessage tst_arenarules)
  target_compile_definitions(${t} PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
endforeach()
# It pools copies of committed designs.
target_compile_definitions(tst_design PRIVATE DTF_RUNS_DIR="${PROJECT_SOURCE_DIR}/bench/results/twelve-missions/runs")
# It reads the committed designs' missions, which must write back as they are.
target_compile_definitions(tst_missionfile PRIVATE DTF_BENCH_RESULTS_DIR="${PROJECT_SOURCE_DIR}/bench/results")

# The command-line test runs the real `dtf` executable; it reads recordings back with dtf_sim, and run
# folders and what the commands should match with dtf_core.
dtf_add_test(tst_cli app/tst_cli.cpp dtf_core)
target_compile_definitions(tst_cli PRIVATE DTF_EXECUTABLE="$<TARGET_FILE:dtf>"
                                           DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                                           DTF_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
add_dependencies(tst_cli dtf)
# Runs the real program many times (designs and tunings, under the sanitizers too): more than 2 minutes.
set_tests_properties(tst_cli PROPERTIES TIMEOUT 400)
# Many small designs, some side by side: minutes under the sanitizers on 2 shared cores.
set_tests_properties(tst_design PROPERTIES TIMEOUT 400)
if(TARGET dtf_mpi AND MPIEXEC_EXECUTABLE)
  # The MPI back end is built: run designs under mpirun as well.
  target_compile_definitions(tst_cli PRIVATE DTF_MPIRUN="${MPIEXEC_EXECUTABLE}")
  # A pool-level check that needs ranks of its own (tst_cli runs it under mpirun).
  add_executable(mpi_pool_after_error app/mpi_pool_after_error.cpp)
  target_link_libraries(mpi_pool_after_error PRIVATE dtf_mpi)
  dtf_configure_target(mpi_pool_after_error)
  target_compile_definitions(tst_cli PRIVATE DTF_MPI_POOL_HELPER="$<TARGET_FILE:mpi_pool_after_error>")
  add_dependencies(tst_cli mpi_pool_after_error)
  # A rank that speaks the wire of another build, to be refused.
  add_executable(mpi_other_build app/mpi_other_build.cpp)
  target_link_libraries(mpi_other_build PRIVATE dtf_mpi)
  dtf_configure_target(mpi_other_build)
  target_compile_definitions(tst_cli PRIVATE DTF_MPI_OTHER_BUILD="$<TARGET_FILE:mpi_other_build>")
  add_dependencies(tst_cli mpi_other_build)
endif()

dtf_add_test(tst_colourpalette ui/tst_colourpalette.cpp dtf_ui)
dtf_add_test(tst_demonstrationeditor ui/tst_demonstrationeditor.cpp dtf_ui)
target_compile_definitions(tst_demonstrationeditor PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
# A screen the window's 1280 x 820 fits in (the window keeps itself inside its screen).
set_tests_properties(tst_demonstrationeditor PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screen-1600x1000.json")
dtf_add_test(tst_arenaeditor ui/tst_arenaeditor.cpp dtf_ui)
# On a laptop's screen, 1280 x 800: the offscreen platform's own is 800 x 600.
dtf_add_test(tst_windowlayout ui/tst_windowlayout.cpp dtf_ui)
target_compile_definitions(tst_windowlayout PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
set_tests_properties(tst_windowlayout PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/ui/screen-1280x800.json")
target_compile_definitions(tst_arenaeditor PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                                                   DTF_EXECUTABLE="$<TARGET_FILE:dtf>"
                                                   DTF_MAKE_EXAMPLE_MISSION="$<TARGET_FILE:dtf-make-example-mission>")
add_dependencies(tst_arenaeditor dtf dtf-make-example-mission)
# Three small designs of the example mission run from the run panel.
set_tests_properties(tst_arenaeditor PROPERTIES TIMEOUT 600)
dtf_add_test(tst_figures ui/tst_figures.cpp dtf_ui Qt6::Svg)
dtf_add_test(tst_runpanel ui/tst_runpanel.cpp dtf_ui)
target_compile_definitions(tst_runpanel PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions")
set_tests_properties(tst_runpanel PROPERTIES TIMEOUT 400)
dtf_add_test(tst_statediagram ui/tst_statediagram.cpp dtf_ui)
target_compile_definitions(tst_statediagram PRIVATE
                           DTF_WORKLOAD_FILE="${PROJECT_SOURCE_DIR}/bench/workload/design-workload.json"
                           DTF_RUNS_DIR="${PROJECT_SOURCE_DIR}/bench/results/twelve-missions/runs")
# The tests that lay out state diagrams (the run panel's too, opening committed designs in the Controller
# tab): under the sanitizers, full stacks for allocations, so that the suppression of Graphviz 2.43's own
# leak (tests/lsan.supp) can tell it from any of ours (Graphviz is built without frame pointers: a fast
# unwind stops in its allocator).
set_property(TEST tst_statediagram tst_runpanel APPEND PROPERTY ENVIRONMENT
             "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
dtf_add_test(tst_replay ui/tst_replay.cpp dtf_ui)
target_compile_definitions(tst_replay PRIVATE DTF_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/missions"
                                              DTF_EXECUTABLE="$<TARGET_FILE:dtf>")
add_dependencies(tst_replay dtf)
dtf_add_test(tst_compareview ui/tst_compareview.cpp dtf_ui)
target_compile_definitions(tst_compareview PRIVATE
                           DTF_RUNS_DIR="${PROJECT_SOURCE_DIR}/bench/results/twelve-missions/runs")
set_property(TEST tst_replay tst_compareview tst_windowlayout APPEND PROPERTY ENVIRONMENT
             "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0")
# Not a test: the pictures of the Controller tab and of two designs compared in docs/ (it says how to run it).
add_executable(dtf-views-screenshots ui/views_screenshots.cpp)
target_link_libraries(dtf-views-screenshots PRIVATE dtf_ui Qt6::Test)
target_compile_definitions(dtf-views-screenshots PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf-views-screenshots)
