// SPDX-License-Identifier: Apache-2.0
#include "cell/StateRule.h"

#include "method/State.h"

#include <cmath>

namespace snapid::cell {

namespace {
int signOutside(double v, double deadZone) {
    if (std::abs(v) < deadZone) return 0;
    return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}
} // namespace

std::optional<int> labelState(const snapid::Offset& offset, bool success, const StateDeadZone& deadZone) {
    if (success) return snapid::kSuccessState;
    int sx = signOutside(offset.dx_mm, deadZone.dx_mm);
    int st = signOutside(offset.dtheta_z_deg, deadZone.dtheta_z_deg);
    if (sx == 0 && st == 0) {
        sx = signOutside(offset.dx_mm, 0.0);
        st = signOutside(offset.dtheta_z_deg, 0.0);
        if (sx == 0 && st == 0) return std::nullopt;
    }
    return snapid::stateFromSigns(sx, st);
}

int offsetDirectionState(const snapid::Offset& offset, const StateDeadZone& deadZone) {
    return snapid::stateFromSigns(signOutside(offset.dx_mm, deadZone.dx_mm), signOutside(offset.dtheta_z_deg, deadZone.dtheta_z_deg));
}

} // namespace snapid::cell
