# SPDX-License-Identifier: Apache-2.0
# End-to-end tests of the real FT300 drivers (snapid_ft300) against the wire-level emulators
# (snapid_ft300_emulator): over a pseudo-terminal and over loopback TCP.
find_package(Qt6 REQUIRED COMPONENTS Test SerialPort SerialBus Network)

function(snapid_ft300_test name)
  add_executable(${name} ${name}.cpp SampleLog.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE snapid_ft300 snapid_ft300_emulator Qt6::Test)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60)
endfunction()

snapid_ft300_test(tst_ft300_serial)
snapid_ft300_test(tst_ft300_urcap)
snapid_ft300_test(tst_ft300_emulator)
