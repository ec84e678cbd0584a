# SPDX-License-Identifier: GPL-3.0-or-later
# app: main() functions and argument parsing only. `dtf` links no Qt, so it runs without a display.
add_executable(dtf
  dtf_main.cpp
  FsmCommand.cpp
  SimulateCommand.cpp
)
target_link_libraries(dtf PRIVATE dtf_core CLI11::CLI11)
dtf_configure_target(dtf)
