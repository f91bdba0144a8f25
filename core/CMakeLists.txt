# SPDX-License-Identifier: Apache-2.0
# Plain C++20, no Qt anywhere below this folder (tests/architecture checks it). From the bottom:
# the identification method, the wire protocols, the cell (physics, devices, procedures), the
# project folder.
add_subdirectory(method)
add_subdirectory(protocol)
add_subdirectory(cell)
add_subdirectory(project)
