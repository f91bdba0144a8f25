# SPDX-License-Identifier: Apache-2.0
# The 3-D part viewer: model tests (URDF, FK, meshes, part meshes, camera; no display needed) and GUI
# tests (pixels of the rendered UR3 and parts under xvfb; the no-OpenGL fallback on the offscreen
# platform). The frame-rate benchmark is built here but is not a test (run it by hand).
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

add_executable(tst_partviewer_model tst_partviewer_model.cpp)
target_link_libraries(tst_partviewer_model PRIVATE snapid_widget_partviewer Qt6::Test)
target_compile_definitions(tst_partviewer_model PRIVATE SNAPID_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
add_test(NAME tst_partviewer_model COMMAND tst_partviewer_model)

# COLLADA placement against the same geometry as STL (up_axis, unit, nested node transforms).
add_executable(tst_partviewer_collada tst_partviewer_collada.cpp)
target_link_libraries(tst_partviewer_collada PRIVATE snapid_widget_partviewer Qt6::Test)
add_test(NAME tst_partviewer_collada COMMAND tst_partviewer_collada)

add_executable(tst_partviewer tst_partviewer.cpp)
target_link_libraries(tst_partviewer PRIVATE snapid_widget_partviewer Qt6::Test)
snapid_gui_test(tst_partviewer)
# The same executable without any OpenGL (offscreen platform, GLX off): the message, never a crash.
add_test(NAME tst_partviewer_offscreen COMMAND tst_partviewer fallbackWithoutGl)
set_tests_properties(tst_partviewer_offscreen PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_QPA_OFFSCREEN_NO_GLX=1")

if(SNAPID_BUILD_BENCHMARKS)
  add_executable(bench_partviewer ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_partviewer.cpp)
  target_link_libraries(bench_partviewer PRIVATE snapid_widget_partviewer Qt6::Test)
endif()

# Not a test: the documentation screenshots (docs/images/studio-partviewer*.png).
add_executable(partviewer_screenshots partviewer_screenshots.cpp)
target_link_libraries(partviewer_screenshots PRIVATE snapid_widget_partviewer Qt6::Test)
