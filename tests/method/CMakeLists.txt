# One Qt Test executable per suite; each links only snapid_core (and Qt Test).
function(snapid_core_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_core Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    SNAPID_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

snapid_core_test(tst_state)
