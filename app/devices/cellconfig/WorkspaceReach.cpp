// SPDX-License-Identifier: Apache-2.0
#include "cellconfig/WorkspaceReach.h"

#include "cell/Ur3Kinematics.h"
#include "method/Error.h"
#include "method/NumberText.h"
#include "drivers/ur3/Ur3CellGeometry.h"

#include <array>
#include <cmath>

namespace snapid::cell {

namespace {

constexpr double kDegToRad = 3.141592653589793 / 180.0;

/// The box the envelope allows, in the task frame around the nominal start pose (z down).
struct Box {
    double x_mm, y_mm, above_mm, below_mm, rotation_deg;
};

struct Field {
    const char* key;
    const char* unit;
    double Box::*value;
};

constexpr std::array<Field, 5> kFields{{{"workspaceX_mm", "mm", &Box::x_mm},
                                        {"workspaceY_mm", "mm", &Box::y_mm},
                                        {"workspaceAbove_mm", "mm", &Box::above_mm},
                                        {"workspaceBelow_mm", "mm", &Box::below_mm},
                                        {"workspaceRotation_deg", "deg", &Box::rotation_deg}}};

/// Every corner of the box, at the nominal orientation and tilted by the allowed rotation about
/// each task axis both ways, has a UR3 joint solution.
bool reachable(const Box& box, const snapid::ur3::Ur3CellGeometry& geometry, const Ur3Kinematics& kinematics) {
    const TaskPose start = geometry.nominalStart();
    std::vector<Eigen::Matrix3d> tilts{Eigen::Matrix3d::Identity()};
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0})
            tilts.push_back(Eigen::AngleAxisd(sign * box.rotation_deg * kDegToRad, Eigen::Vector3d::Unit(axis)).toRotationMatrix());
    for (double x : {-box.x_mm, box.x_mm})
        for (double y : {-box.y_mm, box.y_mm})
            for (double z : {-box.above_mm, box.below_mm})
                for (const Eigen::Matrix3d& tilt : tilts) {
                    TaskPose p;
                    p.position_mm = start.position_mm + Eigen::Vector3d(x, y, z);
                    p.rotation = tilt * start.rotation;
                    if (kinematics.inverseAll(geometry.controllerTcpInBase(p)).empty()) return false;
                }
    return true;
}

} // namespace

void checkWorkspaceReach(const CellDescription& cell, const std::string& where) {
    const auto geometry = snapid::ur3::Ur3CellGeometry::fromCellLayout(cellLayoutFor(cell));
    const Ur3Kinematics kinematics;
    const SafetyLimits& s = cell.safety;
    const Box box{s.workspaceX_mm, s.workspaceY_mm, s.workspaceAbove_mm, s.workspaceBelow_mm, s.workspaceRotation_deg};
    if (reachable(box, geometry, kinematics)) return;
    if (!reachable(Box{0, 0, 0, 0, 0}, geometry, kinematics))
        throw snapid::DataError(where + ": geometry.startTcpInBase_mm: the start pose is outside the UR3's reach");
    // Name the first field whose shrinking alone brings the box inside, with its largest value.
    for (const Field& f : kFields) {
        Box smaller = box;
        smaller.*f.value = 0.0;
        if (!reachable(smaller, geometry, kinematics)) continue;
        double inside = 0.0, outside = box.*f.value;
        for (int i = 0; i < 30 && outside - inside > 1e-3; ++i) {
            smaller.*f.value = 0.5 * (inside + outside);
            (reachable(smaller, geometry, kinematics) ? inside : outside) = smaller.*f.value;
        }
        const double limit = std::floor(inside * 10.0) / 10.0; // one decimal, on the safe side
        throw snapid::DataError(where + ": safety." + f.key + ": must be in (0, " + snapid::fixedNumberText(limit, 1) +
                                "] " + f.unit + " for this start pose (the workspace box around it must stay inside the "
                                "UR3's reach), got " + snapid::fixedNumberText(box.*f.value, 1));
    }
    throw snapid::DataError(where + ": safety.workspaceX_mm: the workspace box around the start pose leaves the UR3's "
                            "reach; shrink the workspace fields (workspaceX_mm, workspaceY_mm, workspaceAbove_mm, "
                            "workspaceBelow_mm, workspaceRotation_deg)");
}

} // namespace snapid::cell
