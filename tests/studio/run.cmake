# The run-and-recover workflow (issue 6) on the virtual cell.
add_executable(tst_studio_run tst_studio_run.cpp)
target_link_libraries(tst_studio_run PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_run)
