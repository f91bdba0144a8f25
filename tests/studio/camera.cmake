# SPDX-License-Identifier: Apache-2.0
# The camera workflow's GUI suite (included by tests/studio/CMakeLists.txt).
add_executable(tst_studio_camera tst_studio_camera.cpp)
target_link_libraries(tst_studio_camera PRIVATE snapid_studio_test_base snapid_camera_test_video)
snapid_gui_test(tst_studio_camera)
