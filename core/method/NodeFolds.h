// SPDX-License-Identifier: Apache-2.0
// The held-out machinery of one tree node, shared by the split ranking (TreeBuilder) and the
// self-calibrating search (NodeSearch). Internal to training.
#pragma once

#include "method/TreeBuilder.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace snapid::detail {

std::string where(Phase phase, int nodeId); ///< "phase assembly, node 3"
Eigen::MatrixXd selectRows(const Eigen::MatrixXd& m, const std::vector<int>& rows);

// Held-out features of one fold of a node: the fPCA refitted without the fold's samples (so no
// held-out curve leaks into the basis, method.md), scores standardised on the training part.
struct FoldFeatures {
    std::vector<int> trainPos; // positions within the node's rows
    std::vector<int> testPos;
    std::array<Eigen::MatrixXd, 6> train;
    std::array<Eigen::MatrixXd, 6> test;
    // RBF kernels of the standardised scores, shared by every candidate split of the component:
    // the candidates differ only in their labels.
    std::array<Eigen::MatrixXd, 6> kernelTrain; // train x train
    std::array<Eigen::MatrixXd, 6> kernelTest;  // test x train
};

/// Bitmask of a state set, used to seed a node's folds: the same node gets the same folds however
/// the tree around it was numbered or edited.
uint64_t stateMask(const std::vector<int>& states);

/// The rows (training trials) whose state is in `states` (sorted).
std::vector<int> rowsWithStates(const PhaseTrainingData& data, const std::vector<int>& states);

struct NodeContext {
    const PhaseTrainingData& data;
    const TrainingSettings& settings;
    const TrainingControl& control;
    const std::vector<int>& rows;
    int nodeId;
    bool sharedKernels = true; ///< build the kernels of settings.svm.gamma (the search builds its own)
};

/// Builds the folds in [firstFold, lastFold) (all by default), fPCA refitted without each fold,
/// kernels for settings.svm.gamma unless grid search is on.
std::vector<FoldFeatures> prepareFolds(const NodeContext& ctx, const std::vector<int>& foldOf,
                                       int foldCount, const std::vector<int>& components,
                                       int firstFold = 0, int lastFold = -1);

/// Platt's sigmoid, replaced by the constant prior when it comes out decreasing.
Sigmoid increasingSigmoid(Sigmoid s, const std::vector<int>& labels);

/// A fold's starting alpha from the solution on all rows, rebalanced so that y'a = 0.
std::vector<double> seededAlpha(const std::vector<double>& full, const std::vector<int>& trainPos,
                                const std::vector<int>& y);

/// Fills the held-out decision values of the folds' test rows (folds without test rows skipped).
void heldOutDecisions(const NodeContext& ctx, const std::vector<FoldFeatures>& folds, int j,
                      const std::vector<int>& labels, uint64_t seed, std::vector<double>& decisions,
                      int threads = 1, const std::vector<double>* fullAlpha = nullptr);

/// eq. (1) and the balanced accuracy of held-out decision values, through Platt's sigmoid;
/// `probabilities`, when given, receives each sample's P(C|x).
SplitCandidate scoreDecisions(int j, const std::vector<int>& labels, const std::vector<double>& decisions,
                              std::vector<double>* probabilities = nullptr);

/// heldOutDecisions then scoreDecisions.
SplitCandidate evaluate(const NodeContext& ctx, const std::vector<FoldFeatures>& folds, int j,
                        const std::vector<int>& labels, uint64_t seed);

/// +1 for rows whose state is in positiveStates (sorted), else -1.
std::vector<int> labelsFor(const PhaseTrainingData& data, const std::vector<int>& rows,
                           const std::vector<int>& positiveStates);

} // namespace snapid::detail
