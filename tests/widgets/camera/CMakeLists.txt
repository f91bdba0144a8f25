# SPDX-License-Identifier: Apache-2.0
# The camera view's tests (a GUI suite on a generated video) and its benchmark.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

# The generated test video, shared with the Studio's camera test.
add_library(snapid_camera_test_video STATIC TestVideo.cpp)
target_include_directories(snapid_camera_test_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(snapid_camera_test_video PUBLIC snapid_widget_camera Qt6::Gui)

add_executable(tst_widget_camera tst_widget_camera.cpp)
target_link_libraries(tst_widget_camera PRIVATE snapid_camera_test_video snapid_widget_camera
                      snapid_widget_trialbrowser snapid_test_support Qt6::Test)
snapid_gui_test(tst_widget_camera)

if(SNAPID_BUILD_BENCHMARKS)
  # Per-frame conversion at 640 x 480 and a snapshot's JPEG; run by hand, not a test.
  find_package(benchmark REQUIRED)
  add_executable(bench_camera ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_camera.cpp)
  target_link_libraries(bench_camera PRIVATE snapid_widget_camera Qt6::Gui benchmark::benchmark)
endif()
