# SPDX-License-Identifier: Apache-2.0
# snapid-studio: the desktop application. The window only wires: the views are the widgets/
# libraries (each dock falls back to a "not built" label while its library is missing); the
# project, the cell session and the window live in snapid_studio_lib so the tests can drive them.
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
  ScreenFit.cpp
  StartChecklist.cpp
  DockTitleAction.cpp
  WheelFocusGuard.cpp
  MainWindow.cpp
  MainWindowContext.cpp
  workflows/WorkflowContext.h
  workflows/Workflows.cpp
)
# The workflows: each folder under workflows/ lists its sources in its sources.cmake
# (appending to SNAPID_WORKFLOW_SOURCES, paths relative to this folder).
set(SNAPID_WORKFLOW_SOURCES)
foreach(workflow collection retrain run camera)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/workflows/${workflow}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/workflows/${workflow}/sources.cmake)
  endif()
endforeach()
target_sources(snapid_studio_lib PRIVATE ${SNAPID_WORKFLOW_SOURCES})
target_include_directories(snapid_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snapid_studio_lib PUBLIC
  snapid_method snapid_project snapid_cell snapid_cellconfig snapid_widget_common snapid_widget_trialbrowser Qt6::Widgets)

# Each view is wired when its library exists.
foreach(view partviewer ftplot scorescatter treeeditor)
  if(TARGET snapid_widget_${view})
    string(TOUPPER ${view} upper)
    target_link_libraries(snapid_studio_lib PUBLIC snapid_widget_${view})
    target_compile_definitions(snapid_studio_lib PRIVATE SNAPID_HAVE_${upper})
  endif()
endforeach()

add_executable(snapid-studio main.cpp)
target_link_libraries(snapid-studio PRIVATE snapid_studio_lib)
