// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/ComponentScatter.h"

#include "scorescatter/ContourLines.h"

#include "common/PlotAxis.h"

#include "method/Identifier.h"
#include "method/NodeScatter.h"

#include <algorithm>

namespace snapid::widgets {

ComponentScatter computeComponentScatter(const PhaseModel& phaseModel, const TreeNode& node,
                                         const PhaseTrainingData& data, int component,
                                         const TrainingSettings& settings, int gridColumns, int gridRows) {
    NodeScatter s = nodeScatter(phaseModel, node, data, component, settings);
    ComponentScatter out;
    out.nodeId = s.nodeId;
    out.component = s.component;
    for (const std::string& id : s.trialIds) out.trialIds << QString::fromStdString(id);
    out.states = std::move(s.states);
    out.labels = std::move(s.labels);
    out.scores = std::move(s.scores);
    out.explainedRatio = std::move(s.explainedRatio);
    out.fpca = std::move(s.fpca);
    out.isSplitComponent = s.isSplitComponent;
    if (s.classifier) out.classifier = *s.classifier;

    const int n = out.pointCount();
    if (n > 0) {
        double xlo = out.pc1(0), xhi = xlo, ylo = out.pc2(0), yhi = ylo;
        for (int i = 1; i < n; ++i) {
            xlo = std::min(xlo, out.pc1(i));
            xhi = std::max(xhi, out.pc1(i));
            ylo = std::min(ylo, out.pc2(i));
            yhi = std::max(yhi, out.pc2(i));
        }
        std::tie(out.x0, out.x1) = paddedRange(xlo, xhi, 0.1);
        std::tie(out.y0, out.y1) = paddedRange(ylo, yhi, 0.1);
    }

    out.isSupportVector.assign(static_cast<size_t>(n), false);
    if (out.classifier && out.classifier->featureCount() == out.scores.cols()) {
        const ProbabilisticSvm& c = *out.classifier;
        // Support vectors are stored standardised; find the trials they came from by position.
        for (int i = 0; i < n; ++i) {
            const Eigen::VectorXd z = c.standardiser.apply(out.scores.row(i).transpose());
            for (Eigen::Index k = 0; k < c.svm.supportVectors.rows(); ++k)
                if ((c.svm.supportVectors.row(k).transpose() - z).norm() <= 1e-6 * (1.0 + z.norm())) {
                    out.isSupportVector[static_cast<size_t>(i)] = true;
                    break;
                }
        }
        if (c.featureCount() >= 2) {
            out.decisionGrid = c.decisionGrid({out.x0, out.y0}, {out.x1, out.y1}, gridColumns, gridRows);
            // The regions and the boundary are the walk's: the side a trial is sent to.
            const NodeWalk walk = treeWalk(phaseModel);
            out.walkedByProbability = walksByProbability(node, walk);
            out.walkGrid = out.decisionGrid.unaryExpr([&](double f) { return walkScore(node, f, walk); });
            out.boundary = contourSegments(out.walkGrid, out.x0, out.x1, out.y0, out.y1, 0.0);
            out.margins = contourSegments(out.decisionGrid, out.x0, out.x1, out.y0, out.y1, 1.0);
            const auto lower = contourSegments(out.decisionGrid, out.x0, out.x1, out.y0, out.y1, -1.0);
            out.margins.insert(out.margins.end(), lower.begin(), lower.end());
        }
    }
    return out;
}

} // namespace snapid::widgets
