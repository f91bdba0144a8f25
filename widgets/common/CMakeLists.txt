# What every view shares: the trial selection and the state colours.
find_package(Qt6 REQUIRED COMPONENTS Core Gui)
add_library(snapid_widget_common STATIC
  StateColors.cpp
  TrialSelection.cpp
)
target_include_directories(snapid_widget_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_common PUBLIC snapid_core Qt6::Core Qt6::Gui)
