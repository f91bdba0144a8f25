// SPDX-License-Identifier: Apache-2.0
// What the score scatter draws for one component of a node, computed off the GUI thread: the
// training trials' scores, the view range and, on the node's own component, the SVM's regions
// as the model's walk sends trials (by the decision value's sign or the Platt probability).
#pragma once

#include "method/Fpca.h"
#include "method/Model.h"
#include "method/Svm.h"
#include "method/TreeBuilder.h"

#include <Eigen/Core>

#include <QLineF>
#include <QStringList>

#include <optional>
#include <vector>

namespace snapid::widgets {

struct ComponentScatter {
    int nodeId = 0;
    int component = 0;
    QStringList trialIds;
    std::vector<int> states;
    std::vector<int> labels;              ///< +1 positive side, -1 the rest
    Eigen::MatrixXd scores;               ///< trials x p
    Eigen::VectorXd explainedRatio;       ///< p
    FpcaFit fpca;                         ///< scores a further curve (the current trial)
    bool isSplitComponent = false;
    std::optional<ProbabilisticSvm> classifier; ///< the node's, on its own component
    std::vector<bool> isSupportVector;    ///< per trial
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1; ///< view range (PC1, PC2), padded around the points
    Eigen::MatrixXd decisionGrid;         ///< rows = PC2 from y0 to y1, columns = PC1 from x0 to x1
    /// decisionGrid measured from the walk's boundary (walkScore): > 0 the positive child's side
    Eigen::MatrixXd walkGrid;
    bool walkedByProbability = false;     ///< the node sends trials by P = 1/2 (walksByProbability)
    std::vector<QLineF> boundary;         ///< walk score 0 (f = 0 or P = 1/2), data coordinates
    std::vector<QLineF> margins;          ///< decision values -1 and +1

    double pc1(int i) const { return scores(i, 0); }
    double pc2(int i) const { return scores.cols() > 1 ? scores(i, 1) : 0.0; }
    int pointCount() const { return static_cast<int>(states.size()); }
};

/// Computes the scatter of `component` at `node` with the core's nodeScatter() (which fits the
/// fPCA for a component the node does not split on: slow, so call it from a worker thread) and,
/// on the split component, the classifier's decision values on a gridColumns x gridRows grid
/// over the view range (ProbabilisticSvm::decisionGrid), its +-1 level lines (the margins), and
/// where the model's walk (core walkScore) changes sides.
ComponentScatter computeComponentScatter(const PhaseModel& phaseModel, const TreeNode& node,
                                         const PhaseTrainingData& data, int component,
                                         const TrainingSettings& settings, int gridColumns = 160,
                                         int gridRows = 120);

} // namespace snapid::widgets
