# SPDX-License-Identifier: Apache-2.0
# The layer map (docs/architecture.md) on the sources: what each folder may include, where Qt may
# appear; the selftest breaks each rule once in a scratch tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture_layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers.py --source ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_layers_selftest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers.py --selftest)
