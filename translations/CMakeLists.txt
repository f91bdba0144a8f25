# SPDX-License-Identifier: Apache-2.0
# The Studio's translations (qt_add_translations over translations/*.ts). One catalogue per
# source tree, so that lupdate of one tree never drops the other's strings:
#   snapid_studio_<lang>.ts   app/studio/**   (the window, the workflows)
#   snapid_widgets_<lang>.ts  widgets/**      (the views)
# Each .ts is kept current with (docs/architecture.md, "Translations"):
#   /usr/lib/qt6/bin/lupdate -locations none -no-obsolete -silent -source-language en \
#       -target-language <lang> <tree> -ts translations/<catalogue>_<lang>.ts
# (or `cmake --build <dir> --target update_translations`, which runs the same per catalogue).
# The compiled .qm files are embedded in snapid_studio_lib under :/i18n and installed to
# share/snapid/translations, where a .qm dropped in later takes precedence (StudioTranslations).
# The command-line tool `snapid` stays English and loads none of them.
find_package(Qt6 REQUIRED COMPONENTS Core LinguistTools)
include(GNUInstallDirs)

set(SNAPID_TRANSLATIONS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/snapid/translations)
set(SNAPID_LUPDATE_OPTIONS -locations none -no-obsolete -silent)

# Adds the .ts files of `catalogue` (translations/<catalogue>_*.ts, over the sources in
# `source_dir`) and appends their .qm files to the list named by `qm_list`.
function(snapid_translation_catalogue catalogue source_dir qm_list)
  file(GLOB ts_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${catalogue}_*.ts)
  if(NOT ts_files)
    return()
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${source_dir}/*.cpp ${source_dir}/*.h)
  # A target per catalogue only to name its lupdate/lrelease steps (<catalogue>_translations_lupdate).
  add_custom_target(${catalogue}_translations)
  qt_add_translations(${catalogue}_translations
    TS_FILES ${ts_files}
    SOURCES ${sources}
    INCLUDE_DIRECTORIES ${source_dir}
    LUPDATE_OPTIONS ${SNAPID_LUPDATE_OPTIONS}
    QM_FILES_OUTPUT_VARIABLE qm_files)
  set(${qm_list} ${${qm_list}} ${qm_files} PARENT_SCOPE)
endfunction()

set(SNAPID_QM_FILES)
snapid_translation_catalogue(snapid_studio ${PROJECT_SOURCE_DIR}/app/studio SNAPID_QM_FILES)
snapid_translation_catalogue(snapid_widgets ${PROJECT_SOURCE_DIR}/widgets SNAPID_QM_FILES)

if(SNAPID_QM_FILES AND TARGET snapid_studio_lib)
  qt_add_resources(snapid_studio_lib snapid_translations
    PREFIX /i18n
    BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${SNAPID_QM_FILES})
  install(FILES ${SNAPID_QM_FILES} DESTINATION ${SNAPID_TRANSLATIONS_INSTALL_DIR})
endif()
