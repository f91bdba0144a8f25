// SPDX-License-Identifier: Apache-2.0
#include "partviewer/CellPlacement.h"

namespace snapid::widgets::partviewer {

using snapid::cell::TaskPose;

CellPlacement::CellPlacement(const snapid::cell::PartDescription& part, const snapid::cell::VirtualCellSettings& settings)
    : _part(part), _settings(settings), _world(std::make_shared<const snapid::cell::VirtualCellWorld>(part, settings)) {}

// Asks the cell itself, so the viewer cannot drift from the frames the physics uses.
const Eigen::Isometry3d& CellPlacement::taskInBase() const { return _world->taskInBase(); }

TaskPose CellPlacement::startPose(const snapid::cell::PoseOffset& offset) const { return _world->startPose(offset); }

Eigen::Isometry3d CellPlacement::partInBase(const TaskPose& tcp) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = tcp.rotation;
    t.translation() = tcp.position_mm / 1000.0;
    return taskInBase() * t;
}

Eigen::Isometry3d CellPlacement::flangeInBase(const TaskPose& tcp) const {
    return partInBase(tcp) * Eigen::Translation3d(-toolOffset_m());
}

std::optional<snapid::cell::JointAngles> CellPlacement::jointAnglesFor(
    const TaskPose& tcp, const std::optional<snapid::cell::JointAngles>& near) const {
    const snapid::cell::Ur3Kinematics kinematics(_settings.dh, _settings.jointLimits);
    return kinematics.inverseNearest(flangeInBase(tcp), near.value_or(_settings.layout.homeJoints));
}

} // namespace snapid::widgets::partviewer
