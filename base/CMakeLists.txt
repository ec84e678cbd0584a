# SPDX-License-Identifier: GPL-3.0-or-later
# base: what every layer uses and that has nothing to do with simulation: atomic files, reading files and
# versioned JSON, the random generator, parallel loops, durations, folder locks, medians. No Qt.
add_library(dtf_base STATIC
  AtomicFile.cpp
  Duration.cpp
  FolderLock.cpp
  JsonFile.cpp
)
target_include_directories(dtf_base PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(dtf_base PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
dtf_configure_target(dtf_base)
