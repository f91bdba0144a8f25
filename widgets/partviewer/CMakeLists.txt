# SPDX-License-Identifier: Apache-2.0
# snapid_widget_partviewer: the 3-D part viewer. The URDF, mesh, part-mesh, camera and scene classes
# need no OpenGL (tested without a display); SceneRenderer draws them with OpenGL 3.3 core on
# OffscreenRenderer's thread, and PartViewerGlView shows the images.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL Concurrent)
find_package(urdfdom REQUIRED) # brings console_bridge, through which urdfdom reports parse errors
find_package(assimp REQUIRED)

add_library(snapid_widget_partviewer STATIC
  TriangleMesh.cpp
  MeshLoader.cpp
  MeshPathResolver.cpp
  UrdfRobotModel.cpp
  PartMeshes.cpp
  CellPlacement.cpp
  OrbitCamera.cpp
  PartViewerScene.cpp
  OverlayLabels.cpp
  SceneRenderer.cpp
  OffscreenRenderer.cpp
  PartViewerGlView.cpp
  PartViewerWidget.cpp
)
target_include_directories(snapid_widget_partviewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(snapid_widget_partviewer PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(snapid_widget_partviewer
  PUBLIC snapid_cell snapid_widget_common Qt6::Widgets Qt6::OpenGL
  PRIVATE ${urdfdom_LIBRARIES} assimp::assimp Qt6::Concurrent)
# Where the shipped UR3 and part resources are found when no installed copy is: the source tree,
# for programs run from this build tree only (an installed program never reads the source tree).
target_compile_definitions(snapid_widget_partviewer PRIVATE
  SNAPID_PARTVIEWER_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  SNAPID_PARTVIEWER_BUILD_TREE="${PROJECT_BINARY_DIR}")
