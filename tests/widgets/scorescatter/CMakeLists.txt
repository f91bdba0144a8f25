# SPDX-License-Identifier: Apache-2.0
# The score scatter's tests (a GUI suite) and its benchmark.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(tst_widget_scorescatter tst_widget_scorescatter.cpp)
target_link_libraries(tst_widget_scorescatter PRIVATE snapid_widget_scorescatter snapid_test_support Qt6::Test)
snapid_gui_test(tst_widget_scorescatter)

if(SNAPID_BUILD_BENCHMARKS)
  # Redraw time of 400 points with decision regions; run by hand, not a test.
  add_executable(bench_scorescatter ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_scorescatter.cpp)
  target_link_libraries(bench_scorescatter PRIVATE snapid_widget_scorescatter snapid_test_support Qt6::Test)
endif()

# Not a test: the user guide's screenshots (scorescatter_screenshots docs/images).
add_executable(scorescatter_screenshots scorescatter_screenshots.cpp)
target_link_libraries(scorescatter_screenshots PRIVATE snapid_widget_scorescatter snapid_cell)
