# SPDX-License-Identifier: Apache-2.0
# What the views share (widgets/common): the undo group that follows the focus, the plan's and the
# safety limits' texts.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
add_executable(tst_widget_common tst_widget_common.cpp)
target_link_libraries(tst_widget_common PRIVATE snapid_widget_common Qt6::Test)
snapid_gui_test(tst_widget_common)
