# SPDX-License-Identifier: Apache-2.0
# snapid_widget_ftplot: the live F/T plot (QPainter, no Qt Charts) and its overlay of trials.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_library(snapid_widget_ftplot STATIC
  SampleBuffer.cpp
  MinMaxDecimator.cpp
  FtPlotWidget.cpp
  FtPlotPainting.cpp
  FtPlotLabels.cpp
  FtPlotInteraction.cpp
  FtPlotExport.cpp
)
target_include_directories(snapid_widget_ftplot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_ftplot PUBLIC snapid_widget_common snapid_cell Qt6::Widgets)
