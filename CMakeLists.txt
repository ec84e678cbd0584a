# SPDX-FileCopyrightText: 2026 DTF Studio developers
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(dtf-studio VERSION 0.1.0 DESCRIPTION "Design robot swarms from demonstrations" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DTF_BUILD_TESTS "Build the test suite" ON)
option(DTF_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(DTF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DTF_WARNINGS_AS_ERRORS "Treat warnings in our own code as errors" ON)
option(DTF_BUILD_FUZZERS "Build the libFuzzer targets in bench/fuzz (clang only; see bench/fuzz/run.sh)" OFF)

if(DTF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Third-party packages, all from Debian (scripts/setup.sh installs them).
find_package(box2d 2.4 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Test)
find_package(QCustomPlotQt6 REQUIRED)

# Warnings for our own targets only (never for third-party headers, which come in as system includes).
function(dtf_configure_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(DTF_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

add_subdirectory(base)
add_subdirectory(sim)
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)

if(DTF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DTF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DTF_BUILD_FUZZERS)
  add_subdirectory(bench/fuzz)
endif()
