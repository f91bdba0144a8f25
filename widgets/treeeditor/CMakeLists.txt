# SPDX-License-Identifier: Apache-2.0
# The tree editor view (issue 5): tidy drawing of each phase's tree, node inspector with ranked
# candidate splits, the current trial's path, undoable edits retrained off the GUI thread, diff.
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent Svg)
add_library(snapid_widget_treeeditor STATIC
  AccuracyScale.cpp
  SubtreeRetrainer.cpp
  TreeCanvas.cpp
  TreeDiff.cpp
  TreeEditCommands.cpp
  TreeEditorData.cpp
  TreeEditorWidget.cpp
  TreeEditorEdits.cpp
  TreeEditorRefresh.cpp
  TreeEditorExport.cpp
  TreeLayout.cpp
  TreeNodeInspector.cpp
)
target_include_directories(snapid_widget_treeeditor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_treeeditor PUBLIC snapid_widget_common snapid_method Qt6::Widgets
                      PRIVATE Qt6::Concurrent Qt6::Svg)
