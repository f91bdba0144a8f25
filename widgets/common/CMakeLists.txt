# SPDX-License-Identifier: Apache-2.0
# What every view shares: the trial selection, state colours, state and phase names, plot axes and
# image export.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Svg)
add_library(snapid_widget_common STATIC
  StateColors.cpp
  StateText.cpp
  PhaseText.cpp
  TrialSelection.cpp
  PlotAxis.cpp
  ViewExport.cpp
)
target_include_directories(snapid_widget_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_common PUBLIC snapid_method Qt6::Core Qt6::Gui Qt6::Svg)
