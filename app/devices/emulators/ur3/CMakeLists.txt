# SPDX-License-Identifier: Apache-2.0
# snapid_ur3_emulator: the wire-level UR3 emulator (RTDE, dashboard, secondary/URScript) driven by
# the virtual cell. Shares no code with the driver (app/devices/drivers/ur3) beyond snapid_protocol.
find_package(Qt6 REQUIRED COMPONENTS Core Network)
add_library(snapid_ur3_emulator STATIC
  EmulatedWorld.cpp
  UrRegisterBank.cpp
  UrScriptInterpreter.cpp
  EmulatedUrController.cpp
  RtdeServer.cpp
  DashboardServer.cpp
  SecondaryServer.cpp
  Ur3Emulator.cpp
)
set_target_properties(snapid_ur3_emulator PROPERTIES AUTOMOC ON)
target_include_directories(snapid_ur3_emulator PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_ur3_emulator PUBLIC snapid_cell Qt6::Core Qt6::Network)
