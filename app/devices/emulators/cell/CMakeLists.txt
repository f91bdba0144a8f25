# SPDX-License-Identifier: Apache-2.0
# snapid_cell_emulator: the UR3 and FT300 emulators in one process, reading one EmulatedWorld.
add_library(snapid_cell_emulator STATIC
  EmulatedCell.cpp
)
set_target_properties(snapid_cell_emulator PROPERTIES AUTOMOC ON)
target_include_directories(snapid_cell_emulator PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_cell_emulator PUBLIC snapid_ur3_emulator snapid_ft300_emulator)
