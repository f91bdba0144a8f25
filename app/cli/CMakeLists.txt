# SPDX-License-Identifier: Apache-2.0
# snapid: the command-line tool (train, identify, evaluate, inspect, ...).
add_executable(snapid
  main.cpp
  CommandLine.cpp
  Options.cpp
  TextReport.cpp
  SearchReport.cpp
  CalibrationReport.cpp
  TrainCommand.cpp
  IdentifyCommand.cpp
  EvaluateCommand.cpp
  InspectCommand.cpp
  SuggestCommand.cpp
  SimulateCommand.cpp
  RunCommand.cpp
  DemoCommand.cpp
  PlotCommand.cpp
  PngPlot.cpp
  ScoreRegions.cpp
  EmulateCommand.cpp
  DevicesCommand.cpp
  OperatorPrompts.cpp
  ModelsCommand.cpp
  ProjectCommand.cpp
)
find_package(Qt6 REQUIRED COMPONENTS Gui Network)
target_link_libraries(snapid PRIVATE snapid_project snapid_method snapid_cell snapid_cellconfig snapid_cell_emulator Qt6::Gui)
