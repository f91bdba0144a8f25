# SPDX-License-Identifier: Apache-2.0
# What every view shares: the trial selection, state colours, state, phase and channel names, plot axes,
# image export and the undo group that follows the focus.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Svg Widgets)
add_library(snapid_widget_common STATIC
  StateColors.cpp
  ChannelText.cpp
  FocusUndoGroup.cpp
  StateText.cpp
  PhaseText.cpp
  MotionPlanText.cpp
  SafetyLimitText.cpp
  TrialSelection.cpp
  PlotAxis.cpp
  ViewExport.cpp
)
target_include_directories(snapid_widget_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_common PUBLIC snapid_method Qt6::Core Qt6::Gui Qt6::Svg Qt6::Widgets)
