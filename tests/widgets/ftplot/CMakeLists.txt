# SPDX-License-Identifier: Apache-2.0
# The F/T plot's tests (a GUI suite) and its benchmark.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(tst_widget_ftplot tst_widget_ftplot.cpp)
target_link_libraries(tst_widget_ftplot PRIVATE snapid_widget_ftplot snapid_test_support Qt6::Test)
# ExportChecks.h: the export checks both view suites share.
target_include_directories(tst_widget_ftplot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
snapid_gui_test(tst_widget_ftplot)

# The marker labels, axis texts and legend at the Studio's sizes, on virtual-cell data.
add_executable(tst_widget_ftplot_labels tst_widget_ftplot_labels.cpp)
target_link_libraries(tst_widget_ftplot_labels PRIVATE snapid_widget_ftplot Qt6::Test)
snapid_gui_test(tst_widget_ftplot_labels)

if(SNAPID_BUILD_BENCHMARKS)
  # Paint time per frame of the live plot (6 channels at 1 kHz); run by hand, not a test.
  add_executable(bench_ftplot ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_ftplot.cpp)
  target_link_libraries(bench_ftplot PRIVATE snapid_widget_ftplot Qt6::Test)
endif()

# Not a test: the user guide's screenshots (ftplot_screenshots docs/images).
add_executable(ftplot_screenshots ftplot_screenshots.cpp)
target_link_libraries(ftplot_screenshots PRIVATE snapid_widget_ftplot)
