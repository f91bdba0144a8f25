// SPDX-License-Identifier: Apache-2.0
#include "cell/ExpectedPlanStates.h"

#include <cmath>

namespace snapid::cell {

std::map<int, int> expectedStateCounts(const std::vector<PoseOffset>& offsets, int repeats,
                                       const StateDeadZone& deadZone) {
    std::map<int, int> counts;
    for (const PoseOffset& o : offsets) {
        const bool seats = std::abs(o.dx_mm) <= deadZone.dx_mm && std::abs(o.dtheta_z_deg) <= deadZone.dtheta_z_deg;
        if (const auto state = labelState({o.dx_mm, o.dtheta_z_deg}, seats, deadZone)) counts[*state] += repeats;
    }
    return counts;
}

} // namespace snapid::cell
