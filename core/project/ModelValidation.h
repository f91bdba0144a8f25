// SPDX-License-Identifier: Apache-2.0
// How a candidate model does before it is deployed: on a validation dataset, else by k-fold
// cross-validation over the training data (retraining per fold), plus its trees' node accuracies.
#pragma once

#include "method/Dataset.h"
#include "method/Evaluation.h"
#include "method/Identifier.h"
#include "method/Model.h"
#include "method/TrainingSettings.h"
#include "method/TreeBuilder.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace snapid::project {

/// One internal node's stored eq. (1) accuracy (leave-one-out, the paper's Table 1).
struct NodeAccuracy {
    std::string node;      ///< "assembly node 3": phase key and node id
    double accuracy = 0.0; ///< 0..1
};

struct ModelValidation {
    std::string method;            ///< "validation dataset 'NAME'" or "5-fold cross-validation"
    snapid::EvaluationReport report; ///< Tables 2-5 and confusion matrices of the held-out decisions
    double successRate = 0.0;      ///< combined (assembly, probing when uncertain) success, 0..1
    std::vector<std::pair<std::string, double>> nodeAccuracies; ///< "assembly node 3" -> eq. (1)
};

/// Options of validateModel beyond the training control.
struct ValidationOptions {
    snapid::IdentifySettings identify;  ///< thresholds and probing policy of the held-out decisions
    int folds = 0;                      ///< cross-validation folds; 0: the settings' `folds`
    /// Called before each cross-validation fold is trained (fold 0..folds-1); from the calling thread.
    std::function<void(int fold, int folds)> onFold;
};

/// The internal nodes of every phase's tree, in phase then id order, with their eq. (1) accuracy.
std::vector<std::pair<std::string, double>> nodeAccuracies(const snapid::Model& model);

/// Validates `model`: on `validation` when given (snapid::evaluateModel), otherwise by k-fold
/// cross-validation by trial over the labelled trials of `training` (stratified by state; each
/// fold retrains with `settings` on the other folds, the held-out decisions are pooled and scored
/// with snapid::scoreTrials). Progress and cancel through `control` (throws snapid::Cancelled);
/// throws snapid::DataError when there is nothing to validate on.
ModelValidation validateModel(const snapid::Model& model, const snapid::Dataset& training,
                              const snapid::Dataset* validation, const snapid::TrainingSettings& settings,
                              const snapid::TrainingControl& control = {},
                              const ValidationOptions& options = {});

/// The summary kept in a registry entry's "report": method, trials, the three success rates,
/// probed/improved/deteriorated counts, the confusion matrices and the node accuracies.
nlohmann::json validationSummaryJson(const ModelValidation& validation);

} // namespace snapid::project
