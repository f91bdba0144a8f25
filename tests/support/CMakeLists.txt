# Test support shared by the suites and the benchmarks (links only snapid_core).
add_library(snapid_test_support STATIC SyntheticData.cpp)
target_include_directories(snapid_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snapid_test_support PUBLIC snapid_core)
