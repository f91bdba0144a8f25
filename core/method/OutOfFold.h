// SPDX-License-Identifier: Apache-2.0
// Out-of-fold paths of a training set (method.md, section 14): every tree of a model retrained on
// k stratified folds without a trial's fold, then walked with that trial.
#pragma once

#include "method/Dataset.h"
#include "method/Identifier.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <map>
#include <set>
#include <string>
#include <vector>

namespace snapid {

struct OutOfFoldTrial {
    std::string id;
    int state = 0;
    int fold = 0;
    std::map<Phase, PhasePath> paths; ///< the phases the trial and the computed trees have
};

struct OutOfFoldPaths {
    int folds = 0;
    std::set<Phase> phases;             ///< the phases whose trees were retrained
    std::vector<OutOfFoldTrial> trials; ///< the labelled trials, in dataset order

    /// Forgets the paths of `phase` (its tree changed).
    void drop(Phase phase);
};

/// Assigns the labelled trials of `dataset` to `settings.folds` folds stratified by state, trains
/// each phase of `phases` on the other folds as `model` has it (t_span, rate; trainPhase with
/// `settings`: TreeBuilder as is, deterministic for any thread count) and walks the held-out
/// trials. The paths carry the raw (uncalibrated) distributions. The phases in `imposed` train
/// their fold trees with the splits given there imposed (an edited tree's decisions by hand;
/// TreeBuilder::buildWithSplits). Throws DataError when a fold cannot be trained (too few trials
/// or states); Cancelled through `control`.
OutOfFoldPaths outOfFoldPaths(const Model& model, const Dataset& dataset, const TrainingSettings& settings,
                              const std::vector<Phase>& phases, const TrainingControl& control = {},
                              const std::map<Phase, std::vector<TreeNode>>& imposed = {});

} // namespace snapid
