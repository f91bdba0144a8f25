// SPDX-License-Identifier: Apache-2.0
// The success/error state label of a simulated trial: 1 on success, else the offset's sign pattern
// with a dead zone per component.
#pragma once

#include "method/Dataset.h"

#include <optional>

namespace snapid::cell {

/// Components of the offset whose magnitude is below these count as 0. The defaults sit halfway
/// between the paper's grid steps 0.5 and 1.0: on the +-2 mm / +-2 deg grid in 0.5 steps the inner
/// +-0.5 offsets succeed, so a 0.5 component is within tolerance and is not the error's direction.
struct StateDeadZone {
    double dx_mm = 0.75;
    double dtheta_z_deg = 0.75;
};

/// The state of a trial (the paper's Table 1; docs/virtual-cell.md, State labels):
/// - success -> 1;
/// - failure -> stateFromSigns(sign(dx), sign(dtheta_z)), a component inside its dead zone giving 0;
/// - failure with both components inside their dead zones -> the dead zone is dropped and the plain
///   signs are used (the error still has a direction);
/// - failure at exactly zero offset -> nothing (the failure has no direction to label).
std::optional<int> labelState(const snapid::Offset& offset, bool success, const StateDeadZone& deadZone = {});

/// The state whose direction the offset has: stateFromSigns of the signs outside the dead zone
/// (both inside: the success state). Unlike labelState, no fallback to the plain signs.
int offsetDirectionState(const snapid::Offset& offset, const StateDeadZone& deadZone = {});

} // namespace snapid::cell
