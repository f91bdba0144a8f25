// SPDX-License-Identifier: Apache-2.0
// The decision regions `snapid plot scores` shades at a tree node: the side the model's walk
// sends a trial to (core walkScore, as the identifier and the Studio's score scatter decide it)
// and the SVM's margins |f| <= 1 of its decision value.
#pragma once

#include "method/Model.h"

#include <Eigen/Core>

#include <vector>

namespace snapid::cli {

struct ScoreRegions {
    /// The node SVM's decision value f on the grid (rows = y upwards, columns = x): the margins.
    std::vector<std::vector<double>> decision;
    /// f measured from the walk's boundary (walkScore): > 0 the positive child's side.
    std::vector<std::vector<double>> walk;
};

/// The regions of `node` (an internal node of `phaseModel`'s tree, classifying two or more
/// scores) over [lo, hi] on a `columns` x `rows` grid.
ScoreRegions scoreRegions(const PhaseModel& phaseModel, const TreeNode& node, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi, int columns, int rows);

/// Where the walk changes sides at `node`, in the Studio legend's words: "boundary P = 0.5" at a
/// node walked by probability (walksByProbability), else "boundary f = 0".
const char* boundaryLabel(const PhaseModel& phaseModel, const TreeNode& node);

} // namespace snapid::cli
