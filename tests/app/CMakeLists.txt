# SPDX-License-Identifier: Apache-2.0
# End-to-end tests of the snapid command line: the real binary, real files, exit codes.
add_executable(tst_cli tst_cli.cpp)
find_package(Qt6 REQUIRED COMPONENTS Gui)
target_link_libraries(tst_cli PRIVATE snapid_method snapid_test_support snapid_test_cli Qt6::Test Qt6::Gui)
add_dependencies(tst_cli snapid)
add_test(NAME tst_cli COMMAND tst_cli)

# snapid models: the project's model registry through the binary.
add_executable(tst_cli_models tst_cli_models.cpp)
target_link_libraries(tst_cli_models PRIVATE snapid_project snapid_test_support snapid_test_cli Qt6::Test)
add_dependencies(tst_cli_models snapid)
add_test(NAME tst_cli_models COMMAND tst_cli_models)

# snapid simulate's warning before a plan too small to train.
add_executable(tst_cli_plan_size tst_cli_plan_size.cpp)
target_link_libraries(tst_cli_plan_size PRIVATE snapid_method snapid_test_cli Qt6::Test)
add_dependencies(tst_cli_plan_size snapid)
add_test(NAME tst_cli_plan_size COMMAND tst_cli_plan_size)

# snapid simulate --append: a dataset continued with a new plan.
add_executable(tst_cli_append tst_cli_append.cpp)
target_link_libraries(tst_cli_append PRIVATE snapid_method snapid_test_cli Qt6::Test)
add_dependencies(tst_cli_append snapid)
add_test(NAME tst_cli_append COMMAND tst_cli_append)

# Labelled data of another shape (2-9 states, short profiles, no offsets or probes) through the binary.
add_executable(tst_cli_labelled_data tst_cli_labelled_data.cpp)
target_link_libraries(tst_cli_labelled_data PRIVATE snapid_method snapid_test_support snapid_test_cli Qt6::Test)
add_dependencies(tst_cli_labelled_data snapid)
add_test(NAME tst_cli_labelled_data COMMAND tst_cli_labelled_data)

# Numbers in files and streams under a comma-decimal locale (de_DE.UTF-8, compiled by the test).
add_executable(tst_comma_locale tst_comma_locale.cpp)
find_package(Qt6 REQUIRED COMPONENTS Network)
target_link_libraries(tst_comma_locale PRIVATE snapid_ft300_emulator snapid_cell snapid_method snapid_test_support
                      Qt6::Network Qt6::Test)
target_compile_definitions(tst_comma_locale PRIVATE SNAPID_CLI="$<TARGET_FILE:snapid>")
add_dependencies(tst_comma_locale snapid)
add_test(NAME tst_comma_locale COMMAND tst_comma_locale)
set_tests_properties(tst_comma_locale PROPERTIES TIMEOUT 120)

# snapid project init / info.
add_executable(tst_cli_project tst_cli_project.cpp)
target_link_libraries(tst_cli_project PRIVATE snapid_project snapid_test_support snapid_test_cli Qt6::Test)
target_compile_definitions(tst_cli_project PRIVATE SNAPID_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
add_dependencies(tst_cli_project snapid)
add_test(NAME tst_cli_project COMMAND tst_cli_project)

# The training options' --help lines, accepted values and messages from the settings' descriptions.
add_executable(tst_cli_options tst_cli_options.cpp)
target_link_libraries(tst_cli_options PRIVATE snapid_method snapid_test_cli Qt6::Test)
add_dependencies(tst_cli_options snapid)
add_test(NAME tst_cli_options COMMAND tst_cli_options)

# snapid plot scores: the regions follow the model's walk (sign or P = 1/2) as the identifier does.
add_executable(tst_cli_plot tst_cli_plot.cpp)
target_link_libraries(tst_cli_plot PRIVATE snapid_method snapid_test_support snapid_test_cli Qt6::Test Qt6::Gui)
add_dependencies(tst_cli_plot snapid)
add_test(NAME tst_cli_plot COMMAND tst_cli_plot)
