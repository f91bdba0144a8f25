# SPDX-License-Identifier: Apache-2.0
# The wire formats on bytes: one Qt Test executable per suite, linking only snapid_protocol (no
# physics, no cell), with the fuzzers' regression inputs as known-bad frames.
function(snapid_protocol_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE snapid_protocol Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    SNAPID_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

snapid_protocol_test(tst_ur_protocol)
# The FT300 protocol, one suite a concept; Ft300Frames.h is what they share (hex bytes, the reference frames).
snapid_protocol_test(tst_ft300_protocol_stream)
snapid_protocol_test(tst_ft300_protocol_modbus)
snapid_protocol_test(tst_ft300_protocol_emulator)
snapid_protocol_test(tst_ft300_protocol_urcap)
