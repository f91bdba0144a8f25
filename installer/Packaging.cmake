# SPDX-License-Identifier: Apache-2.0
# Install rules and CPack packaging of SnapID (included once from the top-level CMakeLists.txt,
# after the programs' targets exist).
#
# Layout under the prefix (GNUInstallDirs):
#   bin/snapid, bin/snapid-studio
#   share/snapid/resources/        robots/ur3 (URDF + meshes), parts/, cells/, icons/
#   share/applications/            org.snapid.Studio.desktop
#   share/metainfo/                org.snapid.Studio.metainfo.xml
#   share/icons/hicolor/scalable/apps/org.snapid.Studio.svg
#   share/man/man1/                snapid.1.gz, snapid-studio.1.gz
#   share/doc/snapid/              README.md, CHANGELOG.md, changelog.gz (Debian), copyright
# The programs find share/snapid/resources relative to their own location (../share/snapid/...),
# so the package is relocatable (dpkg -x into any folder works).
include(GNUInstallDirs)

# The one reverse-DNS id of the Studio: desktop entry, metainfo, icon (and the Studio's
# QGuiApplication::desktopFileName) use it.
set(SNAPID_APP_ID org.snapid.Studio)
set(SNAPID_RESOURCES_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/snapid/resources)

# The release date of this version comes from its docs/CHANGELOG.md heading ("## 0.1.0 - 2026-12-14"):
# a version bump without a changelog entry does not configure.
set(_changelog ${PROJECT_SOURCE_DIR}/docs/CHANGELOG.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_changelog})
file(STRINGS ${_changelog} _release_heading REGEX "^## ${PROJECT_VERSION} - [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]$")
if(NOT _release_heading)
  message(FATAL_ERROR "${_changelog}: no heading \"## ${PROJECT_VERSION} - YYYY-MM-DD\" for the version set in "
                      "${PROJECT_SOURCE_DIR}/CMakeLists.txt (project VERSION ${PROJECT_VERSION}); add the release's entry")
endif()
string(REGEX REPLACE "^## [^ ]+ - " "" SNAPID_RELEASE_DATE "${_release_heading}")

# --- programs ------------------------------------------------------------------------------
install(TARGETS snapid snapid-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# --- resources -----------------------------------------------------------------------------
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/robots ${PROJECT_SOURCE_DIR}/resources/parts
                  ${PROJECT_SOURCE_DIR}/resources/cells ${PROJECT_SOURCE_DIR}/resources/icons
        DESTINATION ${SNAPID_RESOURCES_INSTALL_DIR})

# --- desktop integration -------------------------------------------------------------------
install(FILES ${CMAKE_CURRENT_LIST_DIR}/${SNAPID_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(${CMAKE_CURRENT_LIST_DIR}/${SNAPID_APP_ID}.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/installer/${SNAPID_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/installer/${SNAPID_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/${SNAPID_APP_ID}.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

# --- documentation -------------------------------------------------------------------------
# Who answers for the package (the .deb's Maintainer and the Debian changelog's signer); a
# distributor sets their own.
set(SNAPID_PACKAGE_MAINTAINER "SnapID maintainers <maintainers@snapid.org>" CACHE STRING
    "Maintainer of the Debian package: \"Name <address>\"")
include(${CMAKE_CURRENT_LIST_DIR}/DebianChangelog.cmake)
set(_doc_build_dir ${PROJECT_BINARY_DIR}/installer/doc)
snapid_write_debian_changelog(${_changelog} snapid "${SNAPID_PACKAGE_MAINTAINER}" ${_doc_build_dir}/changelog)
# Man pages and the Debian changelog compressed as Debian policy asks (gzip -9n: no name, no time).
find_program(SNAPID_GZIP gzip REQUIRED)
set(_compressed "")
foreach(_source IN ITEMS ${CMAKE_CURRENT_LIST_DIR}/snapid.1 ${CMAKE_CURRENT_LIST_DIR}/snapid-studio.1
                         ${_doc_build_dir}/changelog)
  get_filename_component(_name ${_source} NAME)
  add_custom_command(OUTPUT ${_doc_build_dir}/${_name}.gz
    COMMAND ${CMAKE_COMMAND} -E copy ${_source} ${_doc_build_dir}/gz/${_name}
    COMMAND ${SNAPID_GZIP} -9nf ${_doc_build_dir}/gz/${_name}
    COMMAND ${CMAKE_COMMAND} -E rename ${_doc_build_dir}/gz/${_name}.gz ${_doc_build_dir}/${_name}.gz
    DEPENDS ${_source} VERBATIM)
  list(APPEND _compressed ${_doc_build_dir}/${_name}.gz)
endforeach()
add_custom_target(snapid_compressed_docs ALL DEPENDS ${_compressed})
install(FILES ${_doc_build_dir}/snapid.1.gz ${_doc_build_dir}/snapid-studio.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# share/doc/<package name> (Debian policy), not GNUInstallDirs' share/doc/SnapID.
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${_changelog} ${_doc_build_dir}/changelog.gz
              ${CMAKE_CURRENT_LIST_DIR}/copyright
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/snapid)

# --- packages ------------------------------------------------------------------------------
# `cmake --build build/release --target package` (or `cpack -G DEB` in the build folder) writes
# build/release/snapid_<version>_<arch>.deb and snapid-<version>-Linux.tar.gz.
set(CPACK_PACKAGE_NAME snapid)
set(CPACK_PACKAGE_VENDOR "SnapID")
set(CPACK_PACKAGE_CONTACT "${SNAPID_PACKAGE_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/docs/LICENSE)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Lines of at most 80 columns (Debian's extended description).
set(CPACK_PACKAGE_DESCRIPTION
    "SnapID predicts, from the force/torque profile of a snap-fit insertion cut off\n"
    "before the error happens, whether the insertion will succeed or which of eight\n"
    "offset errors it is in, and plans the recovery. This package holds the snapid\n"
    "command-line tool and the SnapID Studio desktop application, with the UR3\n"
    "model, part and cell descriptions they use.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB TGZ)
set(CPACK_SOURCE_GENERATOR "") # no source package: the source is the git repository
set(CPACK_STRIP_FILES ON)
set(CPACK_INCLUDE_TOPLEVEL_DIRECTORY ON)

# The .deb installs under /usr (CPack's default for DEB); the tarball holds the bare tree.
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Dependencies from the binaries' shared libraries (dpkg-shlibdeps, from dpkg-dev), not a list here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# (Debian's libqt6gui6 carries the xcb platform plugin, so the linked libraries are all it needs.)
# The Studio's 3-D view renders through Mesa when there is no GPU driver; xvfb lets the
# --screenshot option run on a headless machine. Neither is a library the binaries link.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, qt6-translations-l10n, fonts-noto-cjk | fonts-ipafont-gothic")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb, xauth")

include(CPack)
