# SPDX-License-Identifier: Apache-2.0
# The Studio's tests: the project (no GUI), the window driven as a user would (under xvfb-run),
# and the real binary's command line. The shared base intercepts modal dialogs.
add_library(snapid_studio_test_base STATIC GuiTestBase.cpp)
target_link_libraries(snapid_studio_test_base PUBLIC snapid_studio_lib snapid_cell Qt6::Test)
target_include_directories(snapid_studio_test_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(tst_studio_window tst_studio_window.cpp)
target_link_libraries(tst_studio_window PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_window)

# The layout at two screen sizes: every dock open, a restored geometry larger than the screen.
add_executable(tst_studio_layout tst_studio_layout.cpp)
target_link_libraries(tst_studio_layout PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_layout SCREEN 1600x1000 TEST_NAME tst_studio_layout_1600x1000)
snapid_gui_test(tst_studio_layout SCREEN 1280x800 TEST_NAME tst_studio_layout_1280x800)

# Input: the wheel over spin boxes, New Project's folder, Ctrl+N from the trial filter.
add_executable(tst_studio_input tst_studio_input.cpp)
target_link_libraries(tst_studio_input PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_input)

# Guidance: the getting-started checklist, the workflows on the toolbar, dock titles, Messages.
add_executable(tst_studio_guidance tst_studio_guidance.cpp)
target_link_libraries(tst_studio_guidance PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_guidance)
snapid_gui_test(tst_studio_guidance SCREEN 1280x800 TEST_NAME tst_studio_guidance_1280x800)

# Every shortcut per context; none is bound twice in one focus chain.
add_executable(tst_studio_shortcuts tst_studio_shortcuts.cpp)
target_link_libraries(tst_studio_shortcuts PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_shortcuts)

add_executable(tst_studio_cli tst_studio_cli.cpp)
target_link_libraries(tst_studio_cli PRIVATE snapid_studio_test_base)
target_compile_definitions(tst_studio_cli PRIVATE SNAPID_STUDIO="$<TARGET_FILE:snapid-studio>")
add_dependencies(tst_studio_cli snapid-studio)
snapid_gui_test(tst_studio_cli)

# Not a test: start-up time of the real binary and the GUI thread's worst stall during a trial.
# Run it under a display: xvfb-run -a build/<dir>/tests/studio/bench_studio
add_executable(bench_studio bench_studio.cpp)
target_link_libraries(bench_studio PRIVATE snapid_studio_test_base)
target_compile_definitions(bench_studio PRIVATE SNAPID_STUDIO="$<TARGET_FILE:snapid-studio>")
add_dependencies(bench_studio snapid-studio)

# The safety chain in the Studio (issue 14): the Stop's latch, the envelope on every motion, stale
# plans refused, closing and SIGTERM during a run (the test runs itself again as a Studio process).
add_executable(tst_studio_safety tst_studio_safety.cpp)
target_link_libraries(tst_studio_safety PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_safety)

add_executable(tst_studio_cell tst_studio_cell.cpp)
target_link_libraries(tst_studio_cell PRIVATE snapid_studio_test_base snapid_cell_emulator)
snapid_gui_test(tst_studio_cell)

# The workflows' GUI tests: each workflow registers its suites in its own file.
foreach(workflow collection retrain run camera)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${workflow}.cmake)
endforeach()

if(SNAPID_BUILD_BENCHMARKS)
  # Not a test: one live trial appended to the views against the whole dataset pushed again.
  add_executable(bench_live_trials ${PROJECT_SOURCE_DIR}/tests/benchmarks/bench_live_trials.cpp)
  target_link_libraries(bench_live_trials PRIVATE snapid_studio_test_base)
endif()

# A new user's first hour through what the window shows: first start, new project, a campaign in
# the wizard, Retrain & Deploy, a run at an offset simulated and executed until seated.
add_executable(tst_studio_first_hour tst_studio_first_hour.cpp)
target_link_libraries(tst_studio_first_hour PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_first_hour)

# The live F/T plot's markers: each phase of a live trial marked once (issue 16).
add_executable(tst_studio_live_markers tst_studio_live_markers.cpp)
target_link_libraries(tst_studio_live_markers PRIVATE snapid_studio_test_base)
snapid_gui_test(tst_studio_live_markers)
