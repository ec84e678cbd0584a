# SPDX-License-Identifier: GPL-3.0-or-later
# app: main() functions and argument parsing only. `dtf` links no Qt, so it runs without a display.
add_executable(dtf
  dtf_main.cpp
  Cluster.cpp
  ControllerChoice.cpp
  DesignCommand.cpp
  ExperimentCommand.cpp
  FiguresCommand.cpp
  FsmCommand.cpp
  MissionCommand.cpp
  ReportCommand.cpp
  SimulateCommand.cpp
  SlotReport.cpp
  TerminalProgress.cpp
  TuneCommand.cpp
)
target_link_libraries(dtf PRIVATE dtf_core CLI11::CLI11)
if(TARGET dtf_mpi)
  target_link_libraries(dtf PRIVATE dtf_mpi)
endif()
target_compile_definitions(dtf PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf)

# The maintainer's tool that wrote missions/ (not installed): see its header for how the demonstrations
# were made.
add_executable(dtf-make-missions tools/make_paper_missions.cpp)
target_link_libraries(dtf-make-missions PRIVATE dtf_core)
dtf_configure_target(dtf-make-missions)

# The desktop program: the window lives in ui/.
add_executable(dtf-studio dtf_studio_main.cpp)
target_link_libraries(dtf-studio PRIVATE dtf_ui)
target_compile_definitions(dtf-studio PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf-studio)

# The maintainer's tool behind the screenshots in docs/ (scripts/screenshots.sh runs it under Xvfb).
add_executable(dtf-studio-screenshots tools/studio_screenshots.cpp)
target_link_libraries(dtf-studio-screenshots PRIVATE dtf_ui Qt6::Test)
target_compile_definitions(dtf-studio-screenshots PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf-studio-screenshots)

# `dtf figures` runs dtf-figures from dtf's own folder: the figures need Qt (offscreen), dtf does not.
add_executable(dtf-figures dtf_figures_main.cpp)
target_link_libraries(dtf-figures PRIVATE dtf_ui CLI11::CLI11)
target_compile_definitions(dtf-figures PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf-figures)
add_dependencies(dtf dtf-figures)

# The maintainer's tool that made missions/examples/WG.json with the editor alone (not installed).
add_executable(dtf-make-example-mission tools/make_example_mission.cpp)
target_link_libraries(dtf-make-example-mission PRIVATE dtf_ui)
target_compile_definitions(dtf-make-example-mission PRIVATE DTF_BUNDLED_MISSIONS="${PROJECT_SOURCE_DIR}/missions")
dtf_configure_target(dtf-make-example-mission)
