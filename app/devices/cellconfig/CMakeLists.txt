# SPDX-License-Identifier: Apache-2.0
# snapid_cellconfig: cell descriptions (which robot and sensor, where, procedure, safety limits) and
# connecting the devices of a described cell: the virtual cell, or a UR3 with an FT300.
find_package(Qt6 REQUIRED COMPONENTS Core Network)
add_library(snapid_cellconfig STATIC
  CellDescription.cpp
  EmulatedPartSupply.cpp
  CellConnection.cpp
  WorkspaceReach.cpp
)
target_include_directories(snapid_cellconfig PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_cellconfig PUBLIC snapid_cell snapid_ur3 snapid_ft300 Qt6::Core Qt6::Network)
