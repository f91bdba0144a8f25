# SPDX-License-Identifier: Apache-2.0
# snapid_widgets: one self-contained view per folder, each its own library (snapid_widget_NAME) so
# that it is usable and testable alone; snapid_widgets links them all for the Studio.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(snapid_widgets INTERFACE)
foreach(view common trialbrowser partviewer ftplot scorescatter treeeditor camera)
  add_subdirectory(${view})
  target_link_libraries(snapid_widgets INTERFACE snapid_widget_${view})
endforeach()
