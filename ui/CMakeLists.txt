# SPDX-License-Identifier: GPL-3.0-or-later
# ui: Qt Widgets and QCustomPlot views over core/. The only layer that sees Qt.
add_library(dtf_ui STATIC
  ColourPalette.cpp
  MainWindow.cpp
  arena/ArenaItem.cpp
  arena/EpuckPainter.cpp
  arena/PatchPath.cpp
  arena/RobotItem.cpp
  arena/StartItem.cpp
  compare/CompareView.cpp
  controller/ControllerView.cpp
  controller/DiagramView.cpp
  controller/StateDiagram.cpp
  controller/StateDiagramLayout.cpp
  document/FileDialogs.cpp
  document/MissionDocument.cpp
  document/RecoveryFile.cpp
  editor/AddRemoveDemonstration.cpp
  editor/ArenaPanel.cpp
  editor/ArenaScene.cpp
  editor/ArenaView.cpp
  editor/DemonstrationEditor.cpp
  editor/EditMissionPart.cpp
  editor/EditSubMissions.cpp
  editor/FeaturePanel.cpp
  editor/MissionBrowser.cpp
  editor/MoveRobots.cpp
  editor/NewMissionDialog.cpp
  editor/RenameMission.cpp
  editor/ReorderDemonstration.cpp
  editor/ShapeHandles.cpp
  editor/ShortcutsDialog.cpp
  editor/WallTimeline.cpp
  help/UserGuide.cpp
  plots/BudgetCurve.cpp
  plots/ConvergencePlot.cpp
  plots/DistanceScatter.cpp
  plots/ExperimentFigures.cpp
  plots/Figure.cpp
  plots/FigureBrowser.cpp
  plots/FigureExport.cpp
  plots/L2BoxPlot.cpp
  plots/NotchedBoxPlot.cpp
  plots/SeedStripPlot.cpp
  plots/WeightHeatMap.cpp
  replay/ReplayRobotItem.cpp
  replay/ReplayView.cpp
  replay/TimelineSlider.cpp
  runs/BackgroundJob.cpp
  runs/DesignJob.cpp
  runs/DesignQueue.cpp
  runs/DesignSettingsForm.cpp
  runs/DurationEstimate.cpp
  runs/EvaluationJob.cpp
  runs/EvaluationPanel.cpp
  runs/RunList.cpp
  runs/RunPanel.cpp
  runs/RunSummary.cpp
  runs/SeedScores.cpp
  runs/SittingPace.cpp
)
set_target_properties(dtf_ui PROPERTIES AUTOMOC ON)
target_include_directories(dtf_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dtf_ui PUBLIC dtf_core Qt6::Gui Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6 Qt6::Svg Qt6::PrintSupport)
# Graphviz (cgraph + gvc) lays the state diagrams out, with its dot layout plug-in linked in
# (StateDiagramLayout.cpp says why no plug-in is loaded at run time).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRAPHVIZ REQUIRED IMPORTED_TARGET libgvc libcgraph)
pkg_get_variable(GRAPHVIZ_LIBDIR libgvc libdir)
find_library(GRAPHVIZ_DOT_PLUGIN gvplugin_dot_layout PATHS "${GRAPHVIZ_LIBDIR}/graphviz" NO_DEFAULT_PATH REQUIRED)
target_link_libraries(dtf_ui PRIVATE PkgConfig::GRAPHVIZ ${GRAPHVIZ_DOT_PLUGIN})
dtf_configure_target(dtf_ui)

# Help > User guide: README.md and the screenshots it shows, built in (offline, and always the build's own
# guide). The pictures are the ones README.md links, read from it, so a new screenshot needs no edit here.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
file(READ ${PROJECT_SOURCE_DIR}/README.md readme)
# (Matched from the parenthesis on: a list element with an unbalanced bracket would not split.)
string(REGEX MATCHALL "\\((docs/[^)]+\\.png)\\)" guide_links "${readme}")
set(guide_files ${PROJECT_SOURCE_DIR}/README.md)
foreach(link IN LISTS guide_links)
  string(REGEX REPLACE "^\\((.*)\\)$" "\\1" picture "${link}")
  list(APPEND guide_files ${PROJECT_SOURCE_DIR}/${picture})
endforeach()
list(REMOVE_DUPLICATES guide_files)
qt_add_resources(dtf_ui user_guide PREFIX /guide BASE ${PROJECT_SOURCE_DIR} FILES
  ${guide_files})
