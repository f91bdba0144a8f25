# SPDX-License-Identifier: Apache-2.0
# snapid_ur3: the real UR3 driver on Qt Network (RTDE, dashboard, URScript on the secondary
# interface) and Ur3Arm, the RobotArm on top of them.
find_package(Qt6 REQUIRED COMPONENTS Core Network)
add_library(snapid_ur3 STATIC
  Ur3CellGeometry.cpp
  Ur3RobotState.cpp
  RtdeClient.cpp
  DashboardClient.cpp
  UrScriptSender.cpp
  Ur3Arm.cpp
  Ur3ArmStreaming.cpp
  Ur3ArmFaults.cpp
)
set_target_properties(snapid_ur3 PROPERTIES AUTOMOC ON)
target_include_directories(snapid_ur3 PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_ur3 PUBLIC snapid_cell Qt6::Core Qt6::Network)
