// SPDX-License-Identifier: Apache-2.0
// The task-frame vocabulary shared by the virtual cell and the device interfaces: a tool pose and
// the start-pose offset of the male part.
#pragma once

#include <Eigen/Core>

namespace snapid::cell {

/// A pose of the tool in the task frame: rotation and position (mm). The task frame is the female
/// frame: origin at the centre of the opening on the rim, z down (the insertion direction).
struct TaskPose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
};

/// The start-pose offset of the male part, in the task frame (the paper varies dx and dtheta_z).
struct PoseOffset {
    double dx_mm = 0.0;
    double dy_mm = 0.0;
    double dtheta_x_deg = 0.0;
    double dtheta_y_deg = 0.0;
    double dtheta_z_deg = 0.0;
};

} // namespace snapid::cell
