# snapid: the command-line tool (train, identify, evaluate, inspect, ...).
add_executable(snapid
  main.cpp
  CommandLine.cpp
  Options.cpp
  TextReport.cpp
  TrainCommand.cpp
  IdentifyCommand.cpp
  EvaluateCommand.cpp
  InspectCommand.cpp
  DemoCommand.cpp
)
target_link_libraries(snapid PRIVATE snapid_core snapid_cell)
install(TARGETS snapid RUNTIME DESTINATION bin)
