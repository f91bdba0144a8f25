# SPDX-License-Identifier: Apache-2.0
# End-to-end tests of the UR3 driver (app/devices/drivers/ur3) against the wire-level emulator
# (app/devices/emulators/ur3) over loopback; every emulator binds port 0 so suites run in parallel.
find_package(Qt6 REQUIRED COMPONENTS Test Network)

function(snapid_ur3_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_ur3 snapid_ur3_emulator Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 60)
endfunction()

snapid_ur3_test(tst_ur3_rtde)
snapid_ur3_test(tst_ur3_dashboard)
snapid_ur3_test(tst_ur3_motion)
snapid_ur3_test(tst_ur3_arm)
snapid_ur3_test(tst_ur3_faults)
