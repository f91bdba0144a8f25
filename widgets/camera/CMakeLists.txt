# SPDX-License-Identifier: Apache-2.0
# snapid_widget_camera: a camera, stream or video file (OpenCV) captured on a worker thread, its
# view, and the trial snapshots (trials/<id>.jpg) stored from it.
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets)

# OpenCV core, imgproc, imgcodecs and videoio (installer/install-deps.sh). Debian ships
# OpenCVConfig.cmake only in libopencv-dev, which pulls in every OpenCV module; the four -dev
# packages hold the headers and libraries, found directly when the config is missing.
add_library(snapid_opencv INTERFACE)
find_package(OpenCV 4 QUIET COMPONENTS core imgproc imgcodecs videoio)
if(OpenCV_FOUND)
  target_include_directories(snapid_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(snapid_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
else()
  find_path(SNAPID_OPENCV_INCLUDE_DIR opencv2/videoio.hpp PATH_SUFFIXES opencv4 REQUIRED)
  target_include_directories(snapid_opencv SYSTEM INTERFACE ${SNAPID_OPENCV_INCLUDE_DIR})
  foreach(module core imgproc imgcodecs videoio)
    find_library(SNAPID_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
    target_link_libraries(snapid_opencv INTERFACE ${SNAPID_OPENCV_${module}_LIBRARY})
  endforeach()
endif()

add_library(snapid_widget_camera STATIC
  CameraSourceSpec.cpp
  FrameConversion.cpp
  CaptureWorker.cpp
  CameraSource.cpp
  CameraFrameDisplay.cpp
  TrialSnapshotWriter.cpp
  CameraView.cpp
)
target_include_directories(snapid_widget_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(snapid_widget_camera PUBLIC snapid_widget_common snapid_method snapid_opencv Qt6::Widgets)
