// SPDX-License-Identifier: Apache-2.0
// The safety workspace against the UR3's reach: every corner of the box the envelope allows around
// the cell's start pose (and every tilt it allows there) must have an inverse kinematics solution.
#pragma once

#include "cellconfig/CellDescription.h"

#include <string>

namespace snapid::cell {

/// Throws snapid::DataError naming `where` and the workspace field to shrink, with the range that
/// stays inside the reach for this start pose ("cell.json: safety.workspaceX_mm: must be in
/// (0, 42.1] mm here ..."), or naming geometry.startTcpInBase_mm when the start pose itself is out
/// of reach.
void checkWorkspaceReach(const CellDescription& cell, const std::string& where);

} // namespace snapid::cell
