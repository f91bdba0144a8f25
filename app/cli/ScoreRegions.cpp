// SPDX-License-Identifier: Apache-2.0
#include "ScoreRegions.h"

#include "method/Identifier.h"

namespace snapid::cli {

ScoreRegions scoreRegions(const PhaseModel& phaseModel, const TreeNode& node, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi, int columns, int rows) {
    const Eigen::MatrixXd f = node.classifier.decisionGrid(lo, hi, columns, rows);
    const NodeWalk walk = treeWalk(phaseModel);
    ScoreRegions out;
    out.decision.assign(static_cast<size_t>(f.rows()), std::vector<double>(static_cast<size_t>(f.cols())));
    out.walk = out.decision;
    for (Eigen::Index r = 0; r < f.rows(); ++r)
        for (Eigen::Index c = 0; c < f.cols(); ++c) {
            out.decision[static_cast<size_t>(r)][static_cast<size_t>(c)] = f(r, c);
            out.walk[static_cast<size_t>(r)][static_cast<size_t>(c)] = walkScore(node, f(r, c), walk);
        }
    return out;
}

const char* boundaryLabel(const PhaseModel& phaseModel, const TreeNode& node) {
    return walksByProbability(node, treeWalk(phaseModel)) ? "boundary P = 0.5" : "boundary f = 0";
}

} // namespace snapid::cli
