# SPDX-License-Identifier: Apache-2.0
# snapid_protocol: the wire formats of the UR controller (ur/: RTDE, dashboard, URScript programs
# and the subset parser, the controller's modes) and of the Robotiq FT300 (ft300/: Modbus RTU and
# its CRC, the binary stream, the emulation encoder, the URCap's text stream), encoded and decoded
# on bytes. Plain C++20 on the standard library alone: no Qt, no physics, no identification core,
# so the drivers and the emulators share it and the fuzzers build it with sanitizers.
add_library(snapid_protocol STATIC
  ur/UrRobotMode.cpp
  ur/UrSafetyMode.cpp
  ur/UrRuntimeState.cpp
  ur/RtdeProtocol.cpp
  ur/DashboardProtocol.cpp
  ur/UrScriptProgram.cpp
  ur/UrScriptSubset.cpp
  ft300/Crc16Modbus.cpp
  ft300/Ft300StreamParser.cpp
  ft300/Ft300Modbus.cpp
  ft300/Ft300Emulation.cpp
  ft300/UrcapStreamParser.cpp
)
target_include_directories(snapid_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
