# SPDX-License-Identifier: Apache-2.0
# One Qt Test executable per suite; each links only snapid_method (and Qt Test).
function(snapid_method_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_method snapid_test_support Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    SNAPID_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

snapid_method_test(tst_state)
snapid_method_test(tst_folds)
snapid_method_test(tst_svm)
snapid_method_test(tst_sha256)
# The model file, one suite a concept; ModelFormatFixtures.h is what they share.
snapid_method_test(tst_modelformat_write)
snapid_method_test(tst_modelformat_read)
snapid_method_test(tst_modelformat_validation)
snapid_method_test(tst_modelformat_schema)
snapid_method_test(tst_modelformat_settings)
snapid_method_test(tst_atomic)
snapid_method_test(tst_profile)
snapid_method_test(tst_fpca)
# The dataset folder, one suite a concept; DatasetFixtures.h is what they share.
snapid_method_test(tst_dataset_read)
snapid_method_test(tst_dataset_errors)
snapid_method_test(tst_dataset_write)
snapid_method_test(tst_dataset_digest)
snapid_method_test(tst_dataset_crash)
snapid_method_test(tst_dataset_append)
snapid_method_test(tst_treebuilder)
snapid_method_test(tst_identifier)
snapid_method_test(tst_recovery)
snapid_method_test(tst_evaluation)
snapid_method_test(tst_kernelsvm)
snapid_method_test(tst_splitaccuracy)
snapid_method_test(tst_offset_suggestion)
snapid_method_test(tst_labelled_data)
snapid_method_test(tst_plan_size)
# The search's tests also train on a small virtual-cell plan.
snapid_method_test(tst_search)
snapid_method_test(tst_search_guard)
snapid_method_test(tst_node_walk)
target_link_libraries(tst_search PRIVATE snapid_cell)
snapid_method_test(tst_fusion)
# Trains on virtual-cell campaigns simulated in memory (snapid_cell's batch simulation).
snapid_method_test(tst_self_calibration)
target_link_libraries(tst_self_calibration PRIVATE snapid_cell)
snapid_method_test(tst_edit_recalibration)
# Not a test (no add_test): the measurement of method.md section 15's edits, run by hand.
add_executable(tst_edit_recalibration_measure tst_edit_recalibration_measure.cpp)
target_link_libraries(tst_edit_recalibration_measure PRIVATE snapid_method)
