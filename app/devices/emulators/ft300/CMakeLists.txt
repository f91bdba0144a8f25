# SPDX-License-Identifier: Apache-2.0
# snapid_ft300_emulator: the FT300 at the wire -- Modbus RTU and the binary stream on a
# pseudo-terminal, the URCap text stream on TCP -- with fault injection. Shares only core/protocol's
# pure protocol code with the driver (snapid_ft300), never the driver itself.
find_package(Qt6 REQUIRED COMPONENTS Core Network)

add_library(snapid_ft300_emulator STATIC
  Ft300ReadingSource.cpp
  PseudoTerminal.cpp
  Ft300PtyEmulator.cpp
  Ft300TcpEmulator.cpp
)
set_target_properties(snapid_ft300_emulator PROPERTIES AUTOMOC ON)
target_include_directories(snapid_ft300_emulator PUBLIC ${PROJECT_SOURCE_DIR}/app/devices)
target_link_libraries(snapid_ft300_emulator PUBLIC snapid_cell Qt6::Core Qt6::Network)
