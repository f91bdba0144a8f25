// SPDX-License-Identifier: Apache-2.0
#include "method/NodeScatter.h"

#include <algorithm>
#include <stdexcept>

namespace snapid {

NodeScatter nodeScatter(const PhaseModel& pm, const TreeNode& node, const PhaseTrainingData& data,
                        int component, const TrainingSettings& settings) {
    if (node.isLeaf()) throw std::invalid_argument("node " + std::to_string(node.id) + " is a leaf: it has no scatter");
    if (component < 0 || component > 5) throw std::invalid_argument("component must be 0..5");
    NodeScatter s;
    s.nodeId = node.id;
    s.component = component;
    std::vector<int> rows;
    for (int i = 0; i < data.trialCount(); ++i) {
        const int state = data.states[static_cast<size_t>(i)];
        if (!std::binary_search(node.states.begin(), node.states.end(), state)) continue;
        rows.push_back(i);
        s.trialIds.push_back(data.trialIds[static_cast<size_t>(i)]);
        s.states.push_back(state);
        s.labels.push_back(std::binary_search(node.positiveStates.begin(), node.positiveStates.end(), state) ? +1 : -1);
    }
    const auto& curves = data.curves[static_cast<size_t>(component)];
    Eigen::MatrixXd nodeCurves(static_cast<Eigen::Index>(rows.size()), curves.cols());
    for (size_t k = 0; k < rows.size(); ++k) nodeCurves.row(static_cast<Eigen::Index>(k)) = curves.row(rows[k]);
    s.isSplitComponent = component == node.component;
    FpcaFit fit;
    if (s.isSplitComponent) {
        fit = pm.fpcaOf(node);
        s.classifier = &node.classifier;
    } else if (pm.globalFpca[static_cast<size_t>(component)]) {
        fit = *pm.globalFpca[static_cast<size_t>(component)];
    } else {
        fit = fitFpca(nodeCurves, data.dtSeconds, settings.fpca);
    }
    s.scores = fit.scoresOfRows(nodeCurves);
    s.explainedRatio = fit.explainedRatio;
    s.fpca = std::move(fit);
    return s;
}

} // namespace snapid
