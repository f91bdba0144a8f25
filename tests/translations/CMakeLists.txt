# SPDX-License-Identifier: Apache-2.0
# Translations: the shipped .ts files are complete (lupdate finds nothing new, nothing unfinished,
# placeholders kept), and the Studio shows them.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Fails while snapid_widgets_ja.ts is missing or behind widgets/ too: both catalogues must be complete.
add_test(NAME translations_complete
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py
                 --lupdate $<TARGET_FILE:Qt6::lupdate>
                 ${PROJECT_SOURCE_DIR}/translations/snapid_studio_ja.ts ${PROJECT_SOURCE_DIR}/app/studio
                 ${PROJECT_SOURCE_DIR}/translations/snapid_widgets_ja.ts ${PROJECT_SOURCE_DIR}/widgets)

# The Studio in Japanese, one suite a concept; TranslationFixtures.h is what they share.
if(TARGET snapid_studio_test_base)
  foreach(suite language messages run)
    set(name tst_studio_translations_${suite})
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE snapid_studio_test_base)
    snapid_gui_test(${name})
    # A Japanese desktop: "system" must follow it (the settings choose otherwise in some tests).
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT_MODIFICATION "LANG=set:ja_JP.UTF-8;LC_ALL=unset:;LC_MESSAGES=unset:;LANGUAGE=set:ja")
  endforeach()
endif()
