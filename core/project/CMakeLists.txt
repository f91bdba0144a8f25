# SPDX-License-Identifier: Apache-2.0
# snapid_project: a SnapID project folder (project.json, datasets/, the model registry), plain
# C++ shared by the Studio and the command line.
add_library(snapid_project STATIC
  Project.cpp
  ModelRegistry.cpp
  RegistryEntry.cpp
  RegistryLock.cpp
  ModelValidation.cpp
  AcceptanceGate.cpp
  ProjectSettings.cpp
)
target_include_directories(snapid_project PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_project PUBLIC snapid_method)
