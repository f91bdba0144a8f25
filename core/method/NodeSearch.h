// SPDX-License-Identifier: Apache-2.0
// The self-calibrating search at one tree node (method.md, "Self-calibrating training"): the
// held-out eq. (1) of a node's best-ranked splits at every point of a p x C x gamma grid.
#pragma once

#include "method/NodeFolds.h"

#include <functional>
#include <vector>

namespace snapid::detail {

using GridPoint = ClassifierSetting;

/// The grid, in the order ties are broken: fewer scores, then smaller C, then smaller gamma
/// (the simpler classifier first).
struct SearchGrid {
    std::vector<int> components; ///< ascending, every value <= the node's limit
    std::vector<double> C;       ///< ascending
    std::vector<double> gamma;   ///< ascending

    size_t size() const { return components.size() * C.size() * gamma.size(); }
    size_t index(size_t p, size_t c, size_t g) const { return (p * C.size() + c) * gamma.size() + g; }
    GridPoint at(size_t i) const;
};

/// The settings' grid (searchComponents, svm.gridC, svm.gridGamma), p limited to maxComponents
/// (values above it become maxComponents, so a small node still has a grid).
SearchGrid searchGrid(const TrainingSettings& settings, int maxComponents);

/// Held-out eq. (1) and balanced accuracy of each candidate (component and positive states) at
/// each grid point: result[candidate][grid index]. The folds' fPCA is fitted once with the
/// grid's largest p and its scores truncated for smaller p; each fold's kernel is built once per
/// (component, p, gamma) and shared by every candidate and C; the solutions along ascending C
/// seed each other (a solution for a smaller C is feasible for a larger one).
/// `shares`, when given, receives each held-out trial's share of eq. (1) (eq1Shares, SearchGuard.h):
/// [candidate][grid index][position in ctx.rows].
using GridShares = std::vector<std::vector<std::vector<double>>>;
std::vector<std::vector<SplitCandidate>> scoreGrid(const NodeContext& ctx, const std::vector<int>& foldOf,
                                                   int foldCount,
                                                   const std::vector<SplitCandidate>& candidates,
                                                   const SearchGrid& grid, GridShares* shares = nullptr);

/// scoreGrid averaged over `repeats` fold splits (search.fold_repeats), foldsOf(r) giving split
/// r's fold of each row: eq. (1), the balanced accuracy and the shares are the means over them.
std::vector<std::vector<SplitCandidate>> scoreGridRepeated(const NodeContext& ctx,
                                                           const std::function<std::vector<int>(int)>& foldsOf,
                                                           int repeats, int foldCount,
                                                           const std::vector<SplitCandidate>& candidates,
                                                           const SearchGrid& grid, GridShares* shares = nullptr);

/// The best (candidate, grid point) of a scoreGrid result: highest eq. (1), then balanced
/// accuracy; ties keep the better-ranked candidate, then the earlier grid point.
struct SearchChoice {
    size_t candidate = 0;
    size_t point = 0;
};
SearchChoice bestOfGrid(const std::vector<std::vector<SplitCandidate>>& scores);

} // namespace snapid::detail
