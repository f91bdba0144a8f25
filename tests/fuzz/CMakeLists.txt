# SPDX-License-Identifier: Apache-2.0
# Fuzz targets: libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, one per parser,
# built by the `fuzz` preset (clang, SNAPID_FUZZ=ON; the top CMakeLists adds the flags). In the
# normal build this file only registers the smoke run (label `fuzz`): a test that configures and
# builds the fuzz preset in its own binary dir, then one short run per target on the committed
# corpus and the regression inputs (fuzz.py, docs/robustness.md).
set(SNAPID_FUZZ_TARGETS phase_csv dataset_json model_json part_json cell_json project_files
    offset_csv ft300_stream urcap_stream modbus rtde dashboard urscript urscript_interpreter dashboard_server)
# The targets that run the UR3 emulator's own code (its interpreter and servers, Qt Core, no sockets).
set(SNAPID_FUZZ_EMULATOR_TARGETS urscript_interpreter dashboard_server)

if(SNAPID_FUZZ)
  foreach(target ${SNAPID_FUZZ_TARGETS})
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE snapid_cell snapid_project)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    list(APPEND fuzz_executables fuzz_${target})
  endforeach()
  foreach(target ${SNAPID_FUZZ_EMULATOR_TARGETS})
    target_link_libraries(fuzz_${target} PRIVATE snapid_ur3_emulator)
  endforeach()
  # The cell description reader (with its reach check) without the Qt drivers behind snapid_cellconfig.
  set(cell_description_sources ${PROJECT_SOURCE_DIR}/app/devices/cellconfig/CellDescription.cpp
      ${PROJECT_SOURCE_DIR}/app/devices/cellconfig/WorkspaceReach.cpp
      ${PROJECT_SOURCE_DIR}/app/devices/drivers/ur3/Ur3CellGeometry.cpp)
  target_sources(fuzz_cell_json PRIVATE ${cell_description_sources})
  target_include_directories(fuzz_cell_json PRIVATE ${PROJECT_SOURCE_DIR}/app/devices)
  # Writes the seed corpora with the project's encoders (not a fuzz target).
  add_executable(fuzz_make_corpus make_corpus.cpp ${cell_description_sources})
  target_include_directories(fuzz_make_corpus PRIVATE ${PROJECT_SOURCE_DIR}/app/devices)
  target_link_libraries(fuzz_make_corpus PRIVATE snapid_cell snapid_project snapid_test_support)
  add_custom_target(fuzz_targets DEPENDS ${fuzz_executables} fuzz_make_corpus)
  return()
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(SNAPID_FUZZ_SMOKE_SECONDS 30 CACHE STRING "Seconds of fuzzing per target in the fuzz smoke tests")
set(fuzz_script ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.py)
add_test(NAME fuzz_build COMMAND Python3::Interpreter ${fuzz_script} build --source ${PROJECT_SOURCE_DIR})
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_built TIMEOUT 1800)
foreach(target ${SNAPID_FUZZ_TARGETS})
  add_test(NAME fuzz_${target}
           COMMAND Python3::Interpreter ${fuzz_script} run --source ${PROJECT_SOURCE_DIR}
                   --seconds ${SNAPID_FUZZ_SMOKE_SECONDS} ${target})
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_built
                       TIMEOUT 300)
endforeach()
