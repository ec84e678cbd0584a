# SPDX-License-Identifier: GPL-3.0-or-later
# core: everything a design needs (missions, features, learning, tuning, experiments). No Qt.
configure_file(Version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp @ONLY)
add_library(dtf_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp
  SimulationSummary.cpp
  control/ControllerFile.cpp
  control/FsmExplanation.cpp
  control/FsmString.cpp
  control/ParameterSpace.cpp
  design/DemonstrationDesign.cpp
  design/DesignCost.cpp
  design/DesignBudget.cpp
  design/DesignMethod.cpp
  design/DesignSettings.cpp
  design/ManualBaseline.cpp
  design/RaceDesigner.cpp
  evaluation/Evaluation.cpp
  evaluation/MissionRun.cpp
  evaluation/RecordedRun.cpp
  evaluation/SimulationPool.cpp
  experiment/ExperimentProtocol.cpp
  experiment/ResultsTable.cpp
  features/FeatureMap.cpp
  learning/ApprenticeshipLearning.cpp
  learning/MaxMarginStep.cpp
  mission/Mission.cpp
  mission/MissionFile.cpp
  mission/RobotPlacement.cpp
  mpi/MpiMessage.cpp
  tuning/EliteTesting.cpp
  tuning/ExperimentLog.cpp
  tuning/Expression.cpp
  tuning/ForbiddenConfigurations.cpp
  tuning/InitialConfigurations.cpp
  tuning/IteratedRace.cpp
  tuning/RaceBudget.cpp
  tuning/SamplingModel.cpp
  tuning/ScenarioFile.cpp
  tuning/Statistics.cpp
  tuning/TargetRunner.cpp
  tuning/TuningSpace.cpp
)
target_include_directories(dtf_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Boost 1.74 REQUIRED) # header-only Boost.Math: the distributions of the race's tests
target_link_libraries(dtf_core PUBLIC dtf_base dtf_sim)
# The hand-made machines shipped with the program (ManualBaseline: missions saved elsewhere find them here).
target_compile_definitions(dtf_core PRIVATE DTF_BUNDLED_BASELINE="${PROJECT_SOURCE_DIR}/missions/baseline")
# libsvm has no CMake package in Debian: the library and its header, found directly.
find_library(LIBSVM svm REQUIRED)
find_path(LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
target_include_directories(dtf_core SYSTEM PRIVATE ${LIBSVM_INCLUDE})
target_link_libraries(dtf_core PRIVATE Boost::headers ${LIBSVM})
dtf_configure_target(dtf_core)

# The MPI back end (cluster runs): a library of its own, built when MPI is found, so that the rest of
# the core and the program build and run without it.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(dtf_mpi STATIC mpi/MpiSimulationPool.cpp)
  target_link_libraries(dtf_mpi PUBLIC dtf_core MPI::MPI_CXX)
  target_compile_definitions(dtf_mpi PUBLIC DTF_HAVE_MPI=1)
  dtf_configure_target(dtf_mpi)
  message(STATUS "MPI found: building the MPI back end (dtf_mpi)")
else()
  message(STATUS "MPI not found: dtf runs on threads only")
endif()
