// SPDX-License-Identifier: Apache-2.0
#include "method/PlanSizeCheck.h"

#include <algorithm>
#include <vector>

namespace snapid {

PlanSizeVerdict checkPlanSize(const PlanSize& size) {
    PlanSizeVerdict v;
    std::vector<std::pair<int, int>> byCount; // (trials, state), fewest first, ties by state
    for (const auto& [state, trials] : size.trialsPerState)
        if (trials > 0) byCount.emplace_back(trials, state);
    std::sort(byCount.begin(), byCount.end());
    v.stateCount = static_cast<int>(byCount.size());
    if (v.stateCount < 2) {
        v.trainable = false;
        v.reason = "the plan reaches " + std::to_string(v.stateCount) +
                   " state(s); training needs trials of at least two states";
        return v;
    }
    v.smallStateA = byCount[0].second;
    v.smallStateB = byCount[1].second;
    v.nodeTrials = byCount[0].first + byCount[1].first;
    const int folds = std::clamp(size.folds, 2, v.nodeTrials); // as the tree builder clamps them
    const int largestFold = (v.nodeTrials + folds - 1) / folds;
    v.fitTrials = v.nodeTrials - largestFold;
    if (v.fitTrials > size.components) return v;
    v.trainable = false;
    v.reason = "states " + std::to_string(v.smallStateA) + " and " + std::to_string(v.smallStateB) + " get " +
               std::to_string(byCount[0].first) + " and " + std::to_string(byCount[1].first) +
               " trials: a tree node holding them keeps " + std::to_string(v.fitTrials) + " of its " +
               std::to_string(v.nodeTrials) + " trials when a fold of " + std::to_string(folds) +
               " is held out, too few to fit " + std::to_string(size.components) +
               " fPCA components (training stops there); plan more trials of those states";
    return v;
}

} // namespace snapid
