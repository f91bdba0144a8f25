# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)

# The one version number of SnapID: --version, the model metadata and the packages read it.
project(SnapID VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Snap-fit assembly error identification and recovery")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SNAPID_CCACHE ccache)
if(SNAPID_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SNAPID_CCACHE})
endif()

option(SNAPID_BUILD_TESTS "Build the test suites" ON)
option(SNAPID_BUILD_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O2 and above, a known
# false positive (GCC bug 105651, fixed in GCC 13); it would bury real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# Git revision for --version when built from a checkout.
execute_process(COMMAND git rev-parse --short HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SNAPID_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_path(LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)
add_library(libsvm::libsvm UNKNOWN IMPORTED)
set_target_properties(libsvm::libsvm PROPERTIES
  IMPORTED_LOCATION ${LIBSVM_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${LIBSVM_INCLUDE_DIR})
find_package(Threads REQUIRED)

option(SNAPID_FUZZ "Build only the parsers' libraries and the libFuzzer targets (tests/fuzz; clang: cmake --preset fuzz)" OFF)
if(SNAPID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SNAPID_FUZZ needs clang with libFuzzer: cmake --preset fuzz (installer/install-deps.sh installs it)")
  endif()
  # Every object gets coverage for libFuzzer and both sanitizers; a UB report aborts, so the fuzzer keeps it.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(core)
  add_subdirectory(app/devices/emulators/ur3) # the emulator's interpreter and servers (Qt Core, no socket opened)
  add_subdirectory(tests/support)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(translations) # the Studio's .ts files, compiled into snapid_studio_lib
include(installer/Packaging.cmake)

if(SNAPID_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
