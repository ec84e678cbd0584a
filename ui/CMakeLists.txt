# SPDX-License-Identifier: GPL-3.0-or-later
# ui: Qt Widgets and QCustomPlot views over core/. The only layer that sees Qt.
add_library(dtf_ui STATIC
  ColourPalette.cpp
)
target_include_directories(dtf_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_ui PUBLIC dtf_core Qt6::Gui Qt6::Widgets)
dtf_configure_target(dtf_ui)
