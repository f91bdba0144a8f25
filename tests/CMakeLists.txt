# SPDX-License-Identifier: Apache-2.0
set(CMAKE_AUTOMOC ON)
find_package(Qt6 REQUIRED COMPONENTS Test)

# A GUI test: runs under its own Xvfb server (xvfb-run, a distinct display per test so that
# parallel ctest runs do not race for one), so OpenGL views get a real X server rendered by Mesa.
# Without xvfb-run it falls back to Qt's offscreen platform (GL views then show their message).
find_program(SNAPID_XVFB_RUN xvfb-run)
set_property(GLOBAL PROPERTY SNAPID_GUI_TEST_DISPLAY 140)
# snapid_gui_test(target [SCREEN WxH TEST_NAME name]): the target under its own Xvfb screen
# (1600x1000 unless SCREEN says otherwise; TEST_NAME when one target runs at several sizes).
function(snapid_gui_test name)
  cmake_parse_arguments(GUI "" "SCREEN;TEST_NAME" "" ${ARGN})
  if(NOT GUI_SCREEN)
    set(GUI_SCREEN 1600x1000)
  endif()
  if(NOT GUI_TEST_NAME)
    set(GUI_TEST_NAME ${name})
  endif()
  get_property(display GLOBAL PROPERTY SNAPID_GUI_TEST_DISPLAY)
  math(EXPR next "${display} + 1")
  set_property(GLOBAL PROPERTY SNAPID_GUI_TEST_DISPLAY ${next})
  if(SNAPID_XVFB_RUN)
    add_test(NAME ${GUI_TEST_NAME}
             COMMAND ${SNAPID_XVFB_RUN} -a -n ${display} -s "-screen 0 ${GUI_SCREEN}x24"
                     $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${GUI_TEST_NAME} COMMAND ${name})
    set_tests_properties(${GUI_TEST_NAME} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

add_subdirectory(support)
add_subdirectory(method)
add_subdirectory(app)
add_subdirectory(docs)
add_subdirectory(protocol)
add_subdirectory(cell)
add_subdirectory(emulators)
add_subdirectory(architecture)
add_subdirectory(project)
add_subdirectory(installer)
add_subdirectory(fuzz)
foreach(dir ur3 ft300 cellconfig widgets/common widgets/trialbrowser widgets/partviewer widgets/ftplot
            widgets/scorescatter widgets/treeeditor widgets/camera studio translations)
  add_subdirectory(${dir})
endforeach()
if(SNAPID_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
