# SPDX-License-Identifier: Apache-2.0
# Test support shared by the suites and the benchmarks (links only snapid_method).
add_library(snapid_test_support STATIC SyntheticData.cpp TrialFixtures.cpp LabelledSets.cpp ModelText.cpp)
target_include_directories(snapid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snapid_test_support PUBLIC snapid_method)

# Running the snapid binary from a test (Qt Core's QProcess, so apart from the core-only support).
if(TARGET snapid)
  add_library(snapid_test_cli STATIC CliRun.cpp)
  target_include_directories(snapid_test_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  find_package(Qt6 REQUIRED COMPONENTS Core)
  target_link_libraries(snapid_test_cli PUBLIC Qt6::Core)
  target_compile_definitions(snapid_test_cli PRIVATE SNAPID_CLI="$<TARGET_FILE:snapid>")
  add_dependencies(snapid_test_cli snapid)
endif()

# Not a test: writes the synthetic labelled sets as dataset folders for measurements.
add_executable(write_labelled_sets write_labelled_sets.cpp)
target_link_libraries(write_labelled_sets PRIVATE snapid_test_support)
