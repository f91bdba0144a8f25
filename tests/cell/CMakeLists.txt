# SPDX-License-Identifier: Apache-2.0
# One Qt Test executable per suite; each links only snapid_cell (and through it snapid_method).
function(snapid_cell_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_cell Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    SNAPID_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
    SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

snapid_cell_test(tst_cell_part)
snapid_cell_test(tst_cell_sensor)
snapid_cell_test(tst_cell_robot)
snapid_cell_test(tst_cell_contact)
snapid_cell_test(tst_cell_trial)
snapid_cell_test(tst_cell_devices)
snapid_cell_test(tst_cell_campaign)
snapid_cell_test(tst_guided_campaign)
snapid_cell_test(tst_cell_recovery)
snapid_cell_test(tst_cell_recovery_execution)
# The safety envelope and the safe arm, one suite a concept; SafetyFixtures.h is what they share.
snapid_cell_test(tst_cell_safety_limits)
snapid_cell_test(tst_cell_safety_stops)
snapid_cell_test(tst_cell_safety_faults)
snapid_cell_test(tst_cell_safety_campaign)
snapid_cell_test(tst_cell_start_from_below)
snapid_cell_test(tst_cell_accuracy)
snapid_cell_test(tst_cell_recovery_belief)
snapid_cell_test(tst_cell_messages)
snapid_cell_test(tst_cell_recovery_offsets)

# Not a test: prints the per-state table of the paper's grid and the campaign timing.
add_executable(cell_grid_report cell_grid_report.cpp)
target_link_libraries(cell_grid_report PRIVATE snapid_cell)

# Identification on the paper-like campaigns (a report, not a test).
add_executable(paper_identification_report paper_identification_report.cpp)
target_link_libraries(paper_identification_report PRIVATE snapid_cell)

# Numerical chatter of the contact model over the paper plans (a report, not a test).
add_executable(contact_chatter_report contact_chatter_report.cpp)
target_link_libraries(contact_chatter_report PRIVATE snapid_cell)

# What the probing phases read per state (a report, not a test).
add_executable(probe_profile_report probe_profile_report.cpp)
target_link_libraries(probe_profile_report PRIVATE snapid_cell)
