# SPDX-License-Identifier: Apache-2.0
# The tree editor's tests (a GUI suite) and the tool that makes its documentation screenshot.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
# One suite a concept; TreeEditorFixtures.h is what they share (the trained model, the shown editor).
foreach(suite layout inspector editing recalibration paths)
  set(name tst_widget_treeeditor_${suite})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_widget_treeeditor snapid_test_support Qt6::Test)
  # ExportChecks.h (tests/widgets): the export checks the view suites share.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  snapid_gui_test(${name})
endforeach()

# docs/images/studio-treeeditor.png from a model trained on the virtual cell; run by hand, not a test:
#   xvfb-run -a build/<dir>/tests/widgets/treeeditor/treeeditor_screenshot docs/images/studio-treeeditor.png
add_executable(treeeditor_screenshot treeeditor_screenshot.cpp)
target_link_libraries(treeeditor_screenshot PRIVATE snapid_widget_treeeditor snapid_cell)

if(SNAPID_BUILD_BENCHMARKS)
  # GUI-thread time of painting, showing a model, undo/redo and the deployed diff; run by hand.
  add_executable(bench_treeeditor ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_treeeditor.cpp)
  target_link_libraries(bench_treeeditor PRIVATE snapid_widget_treeeditor snapid_cell Qt6::Test)
endif()
