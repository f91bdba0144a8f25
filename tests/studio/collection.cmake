# The guided collection wizard (app/studio/workflows/collection), driven on the virtual cell.
add_executable(tst_studio_collection tst_studio_collection.cpp)
target_link_libraries(tst_studio_collection PRIVATE snapid_studio_test_base snapid_cell_emulator)
snapid_gui_test(tst_studio_collection)
