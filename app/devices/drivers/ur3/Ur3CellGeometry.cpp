// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/Ur3CellGeometry.h"

namespace snapid::ur3 {

using snapid::cell::TaskPose;

Eigen::Isometry3d isometryFromUrPose(const std::array<double, 6>& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    const Eigen::Vector3d r(p[3], p[4], p[5]);
    if (r.norm() > 1e-12) t.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    return t;
}

std::array<double, 6> urPoseFromIsometry(const Eigen::Isometry3d& t) {
    const Eigen::AngleAxisd aa(t.linear());
    const Eigen::Vector3d r = aa.axis() * aa.angle();
    return {t.translation().x(), t.translation().y(), t.translation().z(), r.x(), r.y(), r.z()};
}

Ur3CellGeometry Ur3CellGeometry::fromCellLayout(const snapid::cell::CellLayout& layout) {
    Ur3CellGeometry g;
    const Eigen::Vector3d origin = layout.startTcpInBase_m - Eigen::Vector3d(0.0, 0.0, layout.startHeight_mm / 1000.0);
    g.taskOrigin_m = {origin.x(), origin.y(), origin.z()};
    g.taskRotationVector_rad = {3.141592653589793, 0.0, 0.0}; // tool z down the base z
    g.toolOffset_m = {layout.toolOffset_m.x(), layout.toolOffset_m.y(), layout.toolOffset_m.z()};
    g.startHeight_mm = layout.startHeight_mm;
    return g;
}

TaskPose Ur3CellGeometry::nominalStart() const {
    TaskPose p;
    p.position_mm = Eigen::Vector3d(0.0, 0.0, -startHeight_mm);
    return p;
}

Eigen::Isometry3d Ur3CellGeometry::taskInBase() const {
    return isometryFromUrPose({taskOrigin_m[0], taskOrigin_m[1], taskOrigin_m[2], taskRotationVector_rad[0],
                               taskRotationVector_rad[1], taskRotationVector_rad[2]});
}

Eigen::Isometry3d Ur3CellGeometry::toolInControllerTcp() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(toolOffset_m[0], toolOffset_m[1], toolOffset_m[2]);
    return t;
}

Eigen::Isometry3d Ur3CellGeometry::controllerTcpInBase(const TaskPose& tcp) const {
    Eigen::Isometry3d inTask = Eigen::Isometry3d::Identity();
    inTask.linear() = tcp.rotation;
    inTask.translation() = tcp.position_mm / 1000.0;
    return taskInBase() * inTask * toolInControllerTcp().inverse();
}

snapid::protocol::UrScriptPose Ur3CellGeometry::controllerPose(const TaskPose& tcp) const {
    const auto p = urPoseFromIsometry(controllerTcpInBase(tcp));
    return {p[0], p[1], p[2], p[3], p[4], p[5]};
}

TaskPose Ur3CellGeometry::taskPose(const std::array<double, 6>& controllerTcpPose) const {
    const Eigen::Isometry3d inTask = taskInBase().inverse() * isometryFromUrPose(controllerTcpPose) * toolInControllerTcp();
    TaskPose p;
    p.rotation = inTask.linear();
    p.position_mm = inTask.translation() * 1000.0;
    return p;
}

} // namespace snapid::ur3
