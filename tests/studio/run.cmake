# SPDX-License-Identifier: Apache-2.0
# The run-and-recover workflow (issue 6) on the virtual cell.
add_executable(tst_studio_run tst_studio_run.cpp)
target_link_libraries(tst_studio_run PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_run)

# The same workflow against the drivers' emulators (the emulated UR3 + FT300, in-process).
add_executable(tst_studio_emulated_run tst_studio_emulated_run.cpp)
target_link_libraries(tst_studio_emulated_run PRIVATE snapid_studio_test_base snapid_cell_emulator)
snapid_gui_test(tst_studio_emulated_run)

# The run session without widgets (QCoreApplication): identify, plan, simulate, discard, log, add.
add_executable(tst_studio_run_session tst_studio_run_session.cpp)
target_link_libraries(tst_studio_run_session PRIVATE snapid_studio_lib Qt6::Test)
add_test(NAME tst_studio_run_session COMMAND tst_studio_run_session)

# The Run dock's list of runs: whole lines at two screen sizes, in English and Japanese.
add_executable(tst_studio_run_list tst_studio_run_list.cpp)
target_link_libraries(tst_studio_run_list PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_run_list SCREEN 1600x1000 TEST_NAME tst_studio_run_list_1600x1000)
snapid_gui_test(tst_studio_run_list SCREEN 1280x800 TEST_NAME tst_studio_run_list_1280x800)
