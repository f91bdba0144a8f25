# SPDX-License-Identifier: Apache-2.0
# snapid_widget_scorescatter: a tree node's fPCA scores over its SVM's decision regions (QPainter).
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent)
add_library(snapid_widget_scorescatter STATIC
  ContourLines.cpp
  ComponentScatter.cpp
  FittedAxisTicks.cpp
  GrowingTrainingData.cpp
  ScoreScatterWidget.cpp
  ScoreScatterPainting.cpp
  ScoreScatterInteraction.cpp
)
target_include_directories(snapid_widget_scorescatter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_scorescatter PUBLIC snapid_widget_common snapid_method Qt6::Widgets
                      PRIVATE Qt6::Concurrent)
