// SPDX-License-Identifier: Apache-2.0
// Where the cell sits in the UR3's base frame: the task frame, SnapID's tool point relative to the
// controller's TCP, and the nominal start pose; converts task-frame poses to base-frame poses.
#pragma once

#include "cell/TaskFrame.h"
#include "protocol/ur/UrScriptProgram.h"
#include "cell/VirtualCellWorld.h"

#include <Eigen/Geometry>

#include <array>

namespace snapid::ur3 {

/// Plain values. The task frame is the female frame (origin at the centre of the opening on the
/// rim, z down = the insertion direction); the controller's TCP is what the pendant's TCP setting
/// makes it (the flange when no TCP is set); SnapID's TCP is the part's bottom centre.
struct Ur3CellGeometry {
    std::array<double, 3> taskOrigin_m{0.30, -0.10, 0.0967};                   ///< in the base frame
    std::array<double, 3> taskRotationVector_rad{3.141592653589793, 0.0, 0.0}; ///< axis-angle, base frame
    std::array<double, 3> toolOffset_m{0.0, 0.0, 0.20}; ///< SnapID's TCP in the controller TCP frame
    double startHeight_mm = 3.3; ///< the nominal start pose: part bottom this far above the rim

    /// The geometry of the virtual cell's layout (what the emulator uses).
    static Ur3CellGeometry fromCellLayout(const snapid::cell::CellLayout& layout = {});

    /// The nominal start pose in the task frame (offset zero).
    snapid::cell::TaskPose nominalStart() const;
    Eigen::Isometry3d taskInBase() const;
    Eigen::Isometry3d toolInControllerTcp() const;
    /// The controller TCP pose (base frame) that puts SnapID's TCP at `tcpInTask`.
    Eigen::Isometry3d controllerTcpInBase(const snapid::cell::TaskPose& tcpInTask) const;
    snapid::protocol::UrScriptPose controllerPose(const snapid::cell::TaskPose& tcpInTask) const;
    /// SnapID's TCP in the task frame from an RTDE actual_TCP_pose [x y z rx ry rz].
    snapid::cell::TaskPose taskPose(const std::array<double, 6>& controllerTcpPose) const;
};

/// [x y z rx ry rz] (m, axis-angle rad) <-> transform.
Eigen::Isometry3d isometryFromUrPose(const std::array<double, 6>& pose);
std::array<double, 6> urPoseFromIsometry(const Eigen::Isometry3d& t);

} // namespace snapid::ur3
