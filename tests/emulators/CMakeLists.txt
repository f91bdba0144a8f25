# SPDX-License-Identifier: Apache-2.0
# The emulators on their own, without any driver: the URScript interpreter runs programs on the
# emulated controller, the RTDE server answers a client written on the protocol layer's encoders
# over loopback (port 0). The drivers against the emulators are tests/ur3 and tests/ft300.
find_package(Qt6 REQUIRED COMPONENTS Test Network)

function(snapid_emulator_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_ur3_emulator Qt6::Test Qt6::Network)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60)
endfunction()

snapid_emulator_test(tst_emulator_urscript)
snapid_emulator_test(tst_emulator_rtde_server)
