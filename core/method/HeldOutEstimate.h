// The nested held-out estimate of a phase's tree (method.md, "Self-calibrating training"): outer
// folds of the training trials; on each, the whole training (the search included) sees only the
// other folds and its tree identifies the held-out trials.
#pragma once

#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <string>
#include <vector>

namespace snapid {

/// The tree trained without one outer fold, and the rows (of the phase data) it never saw.
struct OuterFoldTree {
    std::vector<int> heldOutRows;
    PhaseModel model;
};

/// settings.estimateFolds stratified outer folds (seeded by settings.seed); a fold whose training
/// part cannot be trained (e.g. one state left) is skipped with a warning, never an error.
std::vector<OuterFoldTree> outerFoldTrees(const PhaseTrainingData& data, double tSpanSeconds,
                                          const TrainingSettings& settings, const TrainingControl& control,
                                          std::vector<std::string>& warnings);

/// The rows `rows` of a phase's training data.
PhaseTrainingData selectTrials(const PhaseTrainingData& data, const std::vector<int>& rows);

/// One trial's curves (grid points x 6) as walkTree takes them.
Eigen::MatrixXd trialCurves(const PhaseTrainingData& data, int row);

/// Share of each fold's held-out trials whose leaf is their state; mean and spread over folds.
/// foldSuccess is empty when no fold could be trained.
PhaseSearch heldOutSuccess(const std::vector<OuterFoldTree>& folds, const PhaseTrainingData& data);

} // namespace snapid
