// SPDX-License-Identifier: Apache-2.0
#include "method/PlanSizeCheck.h"

#include <algorithm>
#include <vector>

namespace snapid {

namespace {

std::string plural(int n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

// What the tree builder's small-data fallbacks do at that node (TreeBuilder::planNode, method.md
// 7.6), in words.
std::string consequence(const PlanSizeVerdict& v, int components) {
    if (v.nodeLeaf)
        return "too few to cross-validate a split: the node becomes a leaf of state " + std::to_string(v.leafState) +
               " and the tree cannot identify state " +
               std::to_string(v.leafState == v.smallStateA ? v.smallStateB : v.smallStateA);
    return "too few to fit " + plural(components, "fPCA score") + ": the node uses " +
           plural(v.nodeComponents, "score") + (v.nodeLeaveOneOut ? " and leave-one-out" : "") +
           " instead, and separates those states less reliably";
}

} // namespace

PlanSizeVerdict checkPlanSize(const PlanSize& size) {
    PlanSizeVerdict v;
    std::vector<std::pair<int, int>> byCount; // (trials, state), fewest first, ties by state
    for (const auto& [state, trials] : size.trialsPerState)
        if (trials > 0) byCount.emplace_back(trials, state);
    std::sort(byCount.begin(), byCount.end());
    v.stateCount = static_cast<int>(byCount.size());
    if (v.stateCount < 2) {
        v.trainable = v.fullSettings = false;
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
    v.nodeComponents = size.components;
    if (v.fitTrials > size.components) return v;
    v.fullSettings = false;
    // The tree builder's plan for a node of n trials (scope node): a leaf for n <= 2, else
    // leave-one-out when the folds leave fewer than two curves, and at most (curves left - 1) scores.
    if (v.nodeTrials <= 2) {
        v.nodeLeaf = true;
        v.leafState = byCount[1].first > byCount[0].first ? v.smallStateB : std::min(v.smallStateA, v.smallStateB);
        v.nodeComponents = 0;
    } else {
        v.nodeLeaveOneOut = v.fitTrials < 2;
        const int curvesLeft = v.nodeLeaveOneOut ? v.nodeTrials - 1 : v.fitTrials;
        v.nodeComponents = std::max(1, std::min(curvesLeft - 1, v.nodeTrials - 2));
    }
    v.reason = "states " + std::to_string(v.smallStateA) + " and " + std::to_string(v.smallStateB) + " get " +
               std::to_string(byCount[0].first) + " and " + std::to_string(byCount[1].first) +
               " trials: a tree node holding them keeps " + std::to_string(v.fitTrials) + " of its " +
               std::to_string(v.nodeTrials) + " trials when a fold of " + std::to_string(folds) + " is held out, " +
               consequence(v, size.components) + "; plan more trials of those states";
    return v;
}

} // namespace snapid
