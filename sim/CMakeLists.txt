# SPDX-License-Identifier: GPL-3.0-or-later
# sim: the arena, the e-puck and its sensors, RM3, controllers, physics. No Qt.
add_library(dtf_sim STATIC
  arena/Arena.cpp
  arena/FloorGrid.cpp
  arena/FloorPatch.cpp
  arena/WallSchedule.cpp
  control/Behaviour.cpp
  control/Condition.cpp
  control/RandomWalkController.cpp
  control/StateMachine.cpp
  control/StateMachineController.cpp
  control/SwitchedController.cpp
  physics/FreeMotion.cpp
  physics/PhysicsWorld.cpp
  robot/GroundSensor.cpp
  robot/NeighbourGrid.cpp
  robot/OmnidirectionalCamera.cpp
  robot/ProximitySensor.cpp
  robot/RangeAndBearing.cpp
  robot/ReferenceModel3.cpp
  Recording.cpp
  Simulation.cpp
  StartDistribution.cpp
)
target_include_directories(dtf_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_sim PUBLIC dtf_base PRIVATE box2d::box2d)
dtf_configure_target(dtf_sim)
# The hot path: no errno from math functions lets sqrt compile to one instruction. No fused multiply-adds
# unless written (GCC fuses by default for C++ when the target has FMA, e.g. with -march=native): a seed
# must give the same bits on every x86-64 build.
target_compile_options(dtf_sim PRIVATE -fno-math-errno -ffp-contract=off)
