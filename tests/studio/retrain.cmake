# SPDX-License-Identifier: Apache-2.0
# The retrain-and-deploy workflow (app/studio/workflows/retrain) driven through the window.
add_executable(tst_studio_retrain tst_studio_retrain.cpp)
target_link_libraries(tst_studio_retrain PRIVATE snapid_studio_test_base snapid_cell)
snapid_gui_test(tst_studio_retrain)
