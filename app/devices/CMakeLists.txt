# SPDX-License-Identifier: Apache-2.0
# The device layer, on Qt (Core, Network, SerialPort, SerialBus): the real drivers, the wire-level
# emulators and connecting a described cell. Everything here sits above core/ (plain C++, no Qt);
# includes are rooted here ("drivers/ur3/...", "emulators/ur3/...").
add_subdirectory(drivers/ur3)
add_subdirectory(drivers/ft300)
add_subdirectory(emulators/ur3)
add_subdirectory(emulators/ft300)
add_subdirectory(emulators/cell)
add_subdirectory(cellconfig)
