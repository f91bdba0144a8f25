// SPDX-License-Identifier: Apache-2.0
// The states a collection plan is expected to record, from its offsets alone, for the plan-size
// warning (method/PlanSizeCheck.h) before any trial runs.
#pragma once

#include "cell/StateRule.h"
#include "cell/TaskFrame.h"

#include <map>
#include <vector>

namespace snapid::cell {

/// State -> expected trials of `offsets`, each recorded `repeats` times: an offset whose dx and
/// dtheta_z both lie within the dead zone is expected to seat (state 1, as the paper's inner
/// +-0.5 offsets do); any other gets its sign pattern (labelState). An offset of exactly zero
/// that fails has no state, so zero counts as a success here.
std::map<int, int> expectedStateCounts(const std::vector<PoseOffset>& offsets, int repeats = 1,
                                       const StateDeadZone& deadZone = {});

} // namespace snapid::cell
