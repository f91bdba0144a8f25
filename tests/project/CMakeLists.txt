# SPDX-License-Identifier: Apache-2.0
# The project folder and its model registry (no GUI).
add_executable(tst_project tst_project.cpp)
target_link_libraries(tst_project PRIVATE snapid_project Qt6::Test)
add_test(NAME tst_project COMMAND tst_project)

add_executable(tst_model_registry tst_model_registry.cpp)
target_link_libraries(tst_model_registry PRIVATE snapid_project snapid_test_support Qt6::Test)
target_compile_definitions(tst_model_registry PRIVATE
                           SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
add_test(NAME tst_model_registry COMMAND tst_model_registry)
