# SPDX-License-Identifier: Apache-2.0
# The camera workflow (the Camera dock and the trial snapshot source), on snapid_widget_camera.
list(APPEND SNAPID_WORKFLOW_SOURCES workflows/camera/CameraWorkflow.cpp)
target_link_libraries(snapid_studio_lib PUBLIC snapid_widget_camera)
