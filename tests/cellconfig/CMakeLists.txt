# SPDX-License-Identifier: Apache-2.0
add_executable(tst_cell_description tst_cell_description.cpp)
target_link_libraries(tst_cell_description PRIVATE snapid_cellconfig Qt6::Test)
target_compile_definitions(tst_cell_description PRIVATE SNAPID_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
                           SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
add_test(NAME tst_cell_description COMMAND tst_cell_description)

# End to end: the real drivers of `snapid devices/collect` against `snapid emulate ur3`.
find_package(Qt6 REQUIRED COMPONENTS Network)
add_executable(tst_emulated_cell tst_emulated_cell.cpp)
target_link_libraries(tst_emulated_cell PRIVATE Qt6::Test Qt6::Network)
target_compile_definitions(tst_emulated_cell PRIVATE SNAPID_CLI="$<TARGET_FILE:snapid>")
add_dependencies(tst_emulated_cell snapid)
add_test(NAME tst_emulated_cell COMMAND tst_emulated_cell)

# End to end: every fault the emulators inject stops the CLI with its cause, on time.
add_executable(tst_emulated_faults tst_emulated_faults.cpp)
target_link_libraries(tst_emulated_faults PRIVATE Qt6::Test Qt6::Network)
target_compile_definitions(tst_emulated_faults PRIVATE SNAPID_CLI="$<TARGET_FILE:snapid>")
add_dependencies(tst_emulated_faults snapid)
add_test(NAME tst_emulated_faults COMMAND tst_emulated_faults)
set_tests_properties(tst_emulated_faults PROPERTIES TIMEOUT 1500)
# Kill anywhere, lose nothing: simulate and collect killed with SIGKILL at seeded moments, some
# inside an atomic save (the preloaded KillAtCall library), resumed each time.
add_library(snapid_kill_at_call MODULE KillAtCall.cpp)
target_link_libraries(snapid_kill_at_call PRIVATE ${CMAKE_DL_LIBS})
add_executable(tst_kill_anywhere tst_kill_anywhere.cpp)
target_link_libraries(tst_kill_anywhere PRIVATE snapid_method Qt6::Test Qt6::Network)
target_compile_definitions(tst_kill_anywhere PRIVATE SNAPID_CLI="$<TARGET_FILE:snapid>"
                           SNAPID_KILL_AT_CALL="$<TARGET_FILE:snapid_kill_at_call>")
add_dependencies(tst_kill_anywhere snapid snapid_kill_at_call)
add_test(NAME tst_kill_anywhere COMMAND tst_kill_anywhere)
set_tests_properties(tst_kill_anywhere PROPERTIES TIMEOUT 600)
