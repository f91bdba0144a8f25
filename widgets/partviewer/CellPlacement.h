// SPDX-License-Identifier: Apache-2.0
// Where the task frame, the parts and the tool sit relative to the robot base: the virtual cell's layout.
#pragma once

#include "cell/PartDescription.h"
#include "cell/TaskFrame.h"
#include "cell/Ur3Kinematics.h"
#include "cell/VirtualCellWorld.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>

namespace snapid::widgets::partviewer {

/// The layout the virtual cell uses (VirtualCellWorld): the task (female) frame in the base frame,
/// the tool offset (TCP = centre of the part's bottom face, in the flange frame), the start poses.
class CellPlacement {
public:
    explicit CellPlacement(const snapid::cell::PartDescription& part = snapid::cell::PartDescription::fourHookBox(),
                           const snapid::cell::VirtualCellSettings& settings = {});

    /// Task frame in the robot base frame (m).
    const Eigen::Isometry3d& taskInBase() const;
    /// TCP in the flange frame (m).
    const Eigen::Vector3d& toolOffset_m() const { return _settings.layout.toolOffset_m; }
    const snapid::cell::PartDescription& part() const { return _part; }
    const snapid::cell::VirtualCellSettings& settings() const { return _settings; }

    /// The start pose of an offset in the task frame, as the cell moves to it; {} is the nominal one.
    snapid::cell::TaskPose startPose(const snapid::cell::PoseOffset& offset = {}) const;
    /// The male part frame in the base frame (m) for a tool pose in the task frame.
    Eigen::Isometry3d partInBase(const snapid::cell::TaskPose& tcp) const;
    /// The flange in the base frame (m) for a tool pose in the task frame.
    Eigen::Isometry3d flangeInBase(const snapid::cell::TaskPose& tcp) const;
    /// Joint angles that put the TCP at `tcp` (the IK branch nearest `near`, the cell's home pose by
    /// default); nothing when out of reach.
    std::optional<snapid::cell::JointAngles> jointAnglesFor(const snapid::cell::TaskPose& tcp,
                                                            const std::optional<snapid::cell::JointAngles>& near = {}) const;

private:
    snapid::cell::PartDescription _part;
    snapid::cell::VirtualCellSettings _settings;
    std::shared_ptr<const snapid::cell::VirtualCellWorld> _world; // the frames, from the cell itself
};

} // namespace snapid::widgets::partviewer
