# SPDX-License-Identifier: Apache-2.0
# The guided collection wizard (app/studio/workflows/collection), driven on the virtual cell.
add_executable(tst_studio_collection tst_studio_collection.cpp)
target_link_libraries(tst_studio_collection PRIVATE snapid_studio_test_base snapid_cell_emulator)
snapid_gui_test(tst_studio_collection)

# Resume after a real crash: the test runs itself again as a Studio process and SIGKILLs it mid-campaign.
add_executable(tst_studio_crash_resume tst_studio_crash_resume.cpp)
target_link_libraries(tst_studio_crash_resume PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_crash_resume)

# The taught start pose of the collection wizard (Teach start pose, Reset to nominal, resume).
add_executable(tst_studio_start_pose tst_studio_start_pose.cpp)
target_link_libraries(tst_studio_start_pose PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_start_pose)

# The plan page's warning before a plan too small to train.
add_executable(tst_studio_plan_size tst_studio_plan_size.cpp)
target_link_libraries(tst_studio_plan_size PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_plan_size)

# Continuing the active dataset's campaign (the CLI's --append) through the wizard.
add_executable(tst_studio_collection_append tst_studio_collection_append.cpp)
target_link_libraries(tst_studio_collection_append PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_collection_append)

# Where the wizard opens: beside the live views, at two screen sizes.
add_executable(tst_studio_collection_placement tst_studio_collection_placement.cpp)
target_link_libraries(tst_studio_collection_placement PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_collection_placement SCREEN 1600x1000 TEST_NAME tst_studio_collection_placement_1600x1000)
snapid_gui_test(tst_studio_collection_placement SCREEN 1280x800 TEST_NAME tst_studio_collection_placement_1280x800)

# "Suggest more" lists each suggested offset with why, legibly, at two screen sizes.
add_executable(tst_studio_collection_suggest tst_studio_collection_suggest.cpp)
target_link_libraries(tst_studio_collection_suggest PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_collection_suggest SCREEN 1600x1000 TEST_NAME tst_studio_collection_suggest_1600x1000)
snapid_gui_test(tst_studio_collection_suggest SCREEN 1280x800 TEST_NAME tst_studio_collection_suggest_1280x800)
