# SPDX-License-Identifier: Apache-2.0
# Documentation tests: what the docs show must be what the programs do.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_cli_help
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_help_in_docs.py
                 $<TARGET_FILE:snapid> ${PROJECT_SOURCE_DIR}/docs/cli.md)

# The man pages are written from --help (installer/man_pages.py): the checked-in pages must be
# what the built programs' --help says now.
add_test(NAME docs_man_pages
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/installer/man_pages.py
                 $<TARGET_FILE:snapid> $<TARGET_FILE:snapid-studio> ${PROJECT_SOURCE_DIR}/installer --check)

add_test(NAME docs_links
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/links_in_docs.py ${PROJECT_SOURCE_DIR})

# What the sources and docs cite is in the repository: nothing points at the unpublished notes
# beside the checkout, and every `docs/protocols.md §N.M` names a heading of that page.
add_test(NAME docs_citations
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/citations_in_repo.py ${PROJECT_SOURCE_DIR})

# The program of cli.md's worked example (docs/examples/make_example.cpp), built as the reader
# builds it, so that the example's commands run on the data it writes.
add_executable(docs_make_example ${PROJECT_SOURCE_DIR}/docs/examples/make_example.cpp)
target_link_libraries(docs_make_example PRIVATE snapid_test_support)
set_target_properties(docs_make_example PROPERTIES OUTPUT_NAME make_example)

# Every command shown in README.md and docs/*.md runs (the convention: docs/README.md).
# hardware.md's rehearsal runs `snapid emulate ur3` on its default ports: never beside another.
add_test(NAME docs_commands
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/commands_in_docs.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:snapid> $<TARGET_FILE:snapid-studio>
                 --tool make_example=$<TARGET_FILE:docs_make_example>)
set_tests_properties(docs_commands PROPERTIES TIMEOUT 300 RESOURCE_LOCK snapid_emulator_default_ports)
