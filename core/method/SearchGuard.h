// SPDX-License-Identifier: Apache-2.0
// The per-tree choice of the search's grid point (method.md, "Self-calibrating training"), with
// the one-standard-error guard against selection noise: the best of 48 points on one fold split
// can win by fold noise alone, so the guard takes the simplest point whose score is within one
// standard error of the best (Breiman's rule), the error that of the paired per-trial difference.
#pragma once

#include "method/TrainingSettings.h"
#include "method/Tree.h"

#include <vector>

namespace snapid::detail {

struct SearchGrid; // NodeSearch.h

/// One searched node's held-out scores on the full grid.
struct NodeGridTable {
    std::vector<int> rows;                   ///< the node's trials (rows of the phase data)
    std::vector<SplitCandidate> scores;      ///< per grid point: the node's split scored there
    std::vector<std::vector<double>> shares; ///< per grid point, per row: the trial's share of eq. (1)
};

/// Each held-out trial's share of eq. (1), scaled so that their mean is eq. (1): P(true side)
/// over twice its side's share of the trials (a side with no trials adds its 1/2 to everyone).
std::vector<double> eq1Shares(const std::vector<int>& labels, const std::vector<double>& probabilityC);

/// The grid's indices from the simplest classifier to the most complex: fewer scores p, then a
/// smaller gamma (a smoother kernel), then a smaller C (a softer margin).
std::vector<size_t> simplestFirst(const SearchGrid& grid);

struct TreePointChoice {
    size_t chosen = 0; ///< the tree's point
    size_t best = 0;   ///< the point of the best per-tree score
};

/// The per-tree score of a point is the sum over the nodes of (trials at the node) x eq. (1) there,
/// i.e. the sum of every (node, trial) share. `best` maximises it (ties: the earlier index). With
/// guard OneSe, `chosen` is the first point in simplestFirst order whose score is below the best's
/// by at most one standard error of that difference, the differences paired per trial (each
/// trial's shares summed over its nodes): sqrt(n) x their standard deviation over the n trials.
/// With OneSeScores the same rule looks only at fewer scores: for each p below the best point's,
/// ascending, the best point of that p (C and gamma as the score chooses them). With Separating,
/// `chosen` is the best point among those with the fewest nodes whose held-out decisions send
/// every trial to one side (hard balanced accuracy at most 1/2).
TreePointChoice chooseTreePoint(const std::vector<NodeGridTable>& tables, const SearchGrid& grid,
                                SearchGuard guard, size_t trialCount);

} // namespace snapid::detail
