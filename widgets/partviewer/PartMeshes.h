// SPDX-License-Identifier: Apache-2.0
// Triangle meshes of the snap-fit parts, built from their part description (always in step with it).
#pragma once

#include "partviewer/TriangleMesh.h"

#include "cell/PartDescription.h"

#include <vector>

namespace snapid::widgets::partviewer {

/// One hook: its mesh and the pivot the viewer bends it about to show its deflection.
struct HookMesh {
    TriangleMesh mesh;          ///< arm and catch, part frame (mm)
    Eigen::Vector3d root_mm;    ///< centre of the arm's root, part frame
    Eigen::Vector3d normal;     ///< outward catch normal (unit, xy)
    double beamLength_mm = 0.0; ///< root to tip
};

/// The parts in millimetres. The male part is in the part frame (origin at the centre of its
/// bottom face, z down = the insertion direction), the female in the female (task) frame (origin at
/// the centre of the opening on the rim, z down).
struct PartMeshes {
    TriangleMesh maleBody;      ///< plug, seat shoulder, slots for the hooks
    std::vector<HookMesh> hooks; ///< in the order of PartDescription::hooks
    TriangleMesh female;        ///< rim walls with the hook windows, floor
    double femaleDepth_mm = 0.0; ///< rim to the female's bottom face
    /// The shoulder the gripper holds (part frame): half width along y, and its span above the
    /// bottom face.
    double gripHalfWidth_mm = 0.0;
    double gripBottom_mm = 0.0;
    double gripTop_mm = 0.0;
};

/// Builds the meshes from the description. Simplified where it does not show at viewer scale: the
/// chamfers, the latch lips and the ridges are not modelled; slots and windows are cut only for hooks
/// whose normal is along x or y.
PartMeshes partMeshes(const snapid::cell::PartDescription& part);

} // namespace snapid::widgets::partviewer
