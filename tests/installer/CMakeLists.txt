# SPDX-License-Identifier: Apache-2.0
# The installer test: the .deb from cpack, unpacked into a scratch root, its programs run from there.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME installer_package
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.py
                 ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} $<TARGET_FILE:snapid> $<TARGET_FILE:snapid-studio>)
# cpack re-runs the install rules of the whole build tree: not beside another packaging run.
set_tests_properties(installer_package PROPERTIES TIMEOUT 240 RESOURCE_LOCK snapid_cpack LABELS installer)
