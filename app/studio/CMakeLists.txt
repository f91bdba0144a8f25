# SPDX-License-Identifier: Apache-2.0
# snapid-studio: the desktop application. The window only wires: the views are the widgets/
# libraries, each linked here (a missing one fails the configure); the project, the cell session and the window live in snapid_studio_lib so the tests can drive them.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets)
set(CMAKE_AUTOMOC ON)

add_library(snapid_studio_lib STATIC
  RecentProjects.cpp
  StudioCommandLine.cpp
  LanguageSetting.cpp
  StudioTranslations.cpp
  LanguageMenu.cpp
  CellSession.cpp
  GuiStallMonitor.cpp
  MessageLog.cpp
  CoreMessageText.cpp
  ExcludedTrials.cpp
  StudioStatusBar.cpp
  SafetyStopBar.cpp
  TerminationSignals.cpp
  ViewDock.cpp
  TrialBrowserDock.cpp
  PartViewerDock.cpp
  FtPlotDock.cpp
  ScoreScatterDock.cpp
  TreeEditorDock.cpp
  MessageLogDock.cpp
  Screenshot.cpp
  FlowLayout.cpp
  ScreenFit.cpp
  StartChecklist.cpp
  WheelFocusGuard.cpp
  MainWindow.cpp
  MainWindowMenus.cpp
  MainWindowLayout.cpp
  MainWindowProject.cpp
  MainWindowCell.cpp
  MainWindowClose.cpp
  MainWindowLog.h
  MainWindowContext.cpp
  workflows/WorkflowContext.h
  workflows/Workflows.cpp
)
# The workflows: each folder under workflows/ lists its sources in its sources.cmake
# (appending to SNAPID_WORKFLOW_SOURCES, paths relative to this folder).
set(SNAPID_WORKFLOW_SOURCES)
foreach(workflow collection retrain run camera)
  include(${CMAKE_CURRENT_SOURCE_DIR}/workflows/${workflow}/sources.cmake)
endforeach()
target_sources(snapid_studio_lib PRIVATE ${SNAPID_WORKFLOW_SOURCES})
target_include_directories(snapid_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snapid_studio_lib PUBLIC
  snapid_method snapid_project snapid_cell snapid_cellconfig snapid_widget_common snapid_widget_trialbrowser Qt6::Widgets)

target_link_libraries(snapid_studio_lib PUBLIC snapid_widget_partviewer snapid_widget_ftplot
  snapid_widget_scorescatter snapid_widget_treeeditor)

add_executable(snapid-studio main.cpp)
target_link_libraries(snapid-studio PRIVATE snapid_studio_lib)
