# Documentation tests: what the docs show must be what the programs do.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_cli_help
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_help_in_docs.py
                 $<TARGET_FILE:snapid> ${PROJECT_SOURCE_DIR}/docs/cli.md)
