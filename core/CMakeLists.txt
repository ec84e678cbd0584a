# SPDX-License-Identifier: GPL-3.0-or-later
# core: everything a design needs (missions, features, learning, tuning, experiments). No Qt.
configure_file(Version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp @ONLY)
# The commit, at every build (the script rewrites Commit.cpp only when it changes).
add_custom_target(dtf_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Commit.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/Commit.cpp
  COMMENT "" VERBATIM)
add_library(dtf_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/Commit.cpp
  SimulationSummary.cpp
  control/ControllerFile.cpp
  control/FsmExplanation.cpp
  control/FsmString.cpp
  control/StateName.cpp
  control/ParameterSpace.cpp
  design/DemonstrationDesign.cpp
  design/DesignCost.cpp
  design/DesignBudget.cpp
  design/DesignMethod.cpp
  design/DesignResult.cpp
  design/DesignSeeds.cpp
  design/DesignSettings.cpp
  design/DesignTiming.cpp
  design/IterationRecord.cpp
  design/ManualBaseline.cpp
  design/RaceDesigner.cpp
  design/RunFolder.cpp
  evaluation/Evaluation.cpp
  evaluation/MissionRun.cpp
  evaluation/RecordedRun.cpp
  evaluation/SimulationPool.cpp
  experiment/ExperimentArchive.cpp
  experiment/DesignScheduler.cpp
  experiment/ExperimentProtocol.cpp
  experiment/ExperimentReport.cpp
  experiment/ResultsTable.cpp
  features/FeatureMap.cpp
  learning/ApprenticeshipLearning.cpp
  learning/MaxMarginStep.cpp
  mission/Mission.cpp
  mission/MissionFile.cpp
  mission/MissionIdentity.cpp
  mission/MissionRules.cpp
  mission/PatchEdits.cpp
  mission/RobotPlacement.cpp
  mission/WallPainting.cpp
  mpi/MpiMessage.cpp
  tuning/ConfigurationTable.cpp
  tuning/EliteTesting.cpp
  tuning/ExperimentLog.cpp
  tuning/Expression.cpp
  tuning/ForbiddenConfigurations.cpp
  tuning/InitialConfigurations.cpp
  tuning/IraceNote.cpp
  tuning/IteratedRace.cpp
  tuning/RTable.cpp
  tuning/RaceBudget.cpp
  tuning/SamplingModel.cpp
  tuning/ScenarioFile.cpp
  tuning/ScenarioOptions.cpp
  tuning/Statistics.cpp
  tuning/TargetRunner.cpp
  tuning/TuningReport.cpp
  tuning/TuningRun.cpp
  tuning/TuningSpace.cpp
)
target_include_directories(dtf_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Boost 1.74 REQUIRED) # header-only Boost.Math: the distributions of the race's tests
target_link_libraries(dtf_core PUBLIC dtf_base dtf_sim)
add_dependencies(dtf_core dtf_commit)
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
