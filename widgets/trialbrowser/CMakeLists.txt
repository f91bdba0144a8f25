# SPDX-License-Identifier: Apache-2.0
# The trial browser: the trials of the open dataset as a sortable, filterable table.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Concurrent)
add_library(snapid_widget_trialbrowser STATIC
  TrialTableModel.cpp
  TrialFilterProxy.cpp
  TrialSnapshotPreview.cpp
  TrialBrowserWidget.cpp
)
target_include_directories(snapid_widget_trialbrowser PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_trialbrowser PUBLIC snapid_widget_common snapid_method Qt6::Widgets Qt6::Concurrent)
