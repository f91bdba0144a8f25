// SPDX-License-Identifier: Apache-2.0
// What the Studio's score scatter shows for a tree node: every training trial's fPCA scores for
// one component, its state and side, and the node's classifier where it is that component's.
#pragma once

#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace snapid {

struct NodeScatter {
    int nodeId = 0;
    int component = 0;
    std::vector<std::string> trialIds;  ///< the training trials that reached the node
    std::vector<int> states;
    std::vector<int> labels;            ///< +1 positive side (C), -1 the rest
    Eigen::MatrixXd scores;             ///< trials x p, in the node's fPCA of this component
    Eigen::VectorXd explainedRatio;     ///< p, for the axis labels
    FpcaFit fpca;                       ///< the fit the scores come from: scores further curves (a live trial)
    bool isSplitComponent = false;      ///< the node classifies on this component
    const ProbabilisticSvm* classifier = nullptr; ///< set when isSplitComponent
};

/// The scatter of `component` at an internal node. For the node's own component the scores use
/// the model's stored fPCA; for the others the fPCA is fitted here the same way training does
/// (on the node's curves for scope node, the phase's for scope global). Trials of `data` whose
/// state is not among the node's are left out. Throws std::invalid_argument for a leaf.
NodeScatter nodeScatter(const PhaseModel& phaseModel, const TreeNode& node,
                        const PhaseTrainingData& data, int component, const TrainingSettings& settings);

} // namespace snapid
