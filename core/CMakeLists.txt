# SPDX-License-Identifier: Apache-2.0
add_subdirectory(method)
add_subdirectory(protocol)
add_subdirectory(cell)
add_subdirectory(project)
# Device drivers (Qt Network/SerialPort/SerialBus) and the wire-level emulators: above snapid_cell.
foreach(dir cells)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
