# SPDX-License-Identifier: Apache-2.0
# The trial browser alone: model, filter, selection mirroring, exclude requests.
add_executable(tst_trialbrowser tst_trialbrowser.cpp)
target_link_libraries(tst_trialbrowser PRIVATE snapid_widget_trialbrowser snapid_test_support Qt6::Test)
snapid_gui_test(tst_trialbrowser)
