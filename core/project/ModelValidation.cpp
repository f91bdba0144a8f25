// SPDX-License-Identifier: Apache-2.0
#include "project/ModelValidation.h"

#include "method/Error.h"
#include "method/Folds.h"
#include "method/ReportJson.h"
#include "method/Trainer.h"

#include <algorithm>
#include <map>

namespace snapid::project {

using nlohmann::json;

namespace {

void throwIfCancelled(const snapid::TrainingControl& control) {
    if (control.cancel && control.cancel->load()) throw snapid::Cancelled();
}

/// The same settings for every fold: a probing t_span left to the data is fixed from the whole
/// training set, so a fold missing the shortest probing profile does not train on another grid.
snapid::TrainingSettings foldSettings(const snapid::Dataset& training, const snapid::TrainingSettings& settings) {
    snapid::TrainingSettings fixed = settings;
    if (!fixed.probeTSpanSeconds) {
        const double probe = snapid::phaseTSpanSeconds(training, snapid::Phase::ProbePx, settings);
        if (probe > 0) fixed.probeTSpanSeconds = probe;
    }
    return fixed;
}

ModelValidation crossValidate(const snapid::Dataset& training, const snapid::TrainingSettings& settings,
                              const snapid::TrainingControl& control, const ValidationOptions& options) {
    std::vector<size_t> labelled;
    std::vector<int> states;
    for (size_t i = 0; i < training.trials.size(); ++i)
        if (training.trials[i].state) {
            labelled.push_back(i);
            states.push_back(*training.trials[i].state);
        }
    if (labelled.size() < 4)
        throw snapid::DataError("dataset '" + training.name + "': " + std::to_string(labelled.size()) +
                                " labelled trial(s); cross-validation needs at least 4");
    const int requested = options.folds > 0 ? options.folds : settings.folds;
    // stratifiedFolds clamps k to [2, n]; the folds actually used are counted from its result.
    const std::vector<int> foldOf = snapid::stratifiedFolds(states, requested, settings.seed);
    const int folds = *std::max_element(foldOf.begin(), foldOf.end()) + 1;
    const snapid::TrainingSettings fixed = foldSettings(training, settings);

    // Held-out decisions by trial index, so that the pooled report keeps the dataset's order.
    std::map<size_t, snapid::TrialResult> pooled;
    for (int fold = 0; fold < folds; ++fold) {
        throwIfCancelled(control);
        if (options.onFold) options.onFold(fold, folds);
        snapid::Dataset train;
        snapid::Dataset heldOut;
        train.name = heldOut.name = training.name;
        std::vector<size_t> heldOutIndex;
        for (size_t k = 0; k < labelled.size(); ++k) {
            const snapid::Trial& trial = training.trials[labelled[k]];
            if (foldOf[k] == fold) {
                heldOut.trials.push_back(trial);
                heldOutIndex.push_back(labelled[k]);
            } else {
                train.trials.push_back(trial);
            }
        }
        if (heldOut.trials.empty()) continue;
        snapid::Model foldModel;
        try {
            foldModel = snapid::trainModel(train, fixed, control);
        } catch (const snapid::DataError& e) {
            throw snapid::DataError(std::to_string(folds) + "-fold cross-validation, fold " + std::to_string(fold + 1) +
                                    " (" + std::to_string(train.trials.size()) + " training trials): " + e.what());
        }
        throwIfCancelled(control);
        snapid::EvaluationReport foldReport =
            snapid::evaluateModel(foldModel, heldOut, options.identify, control.threads, control.cancel);
        throwIfCancelled(control);
        for (size_t k = 0; k < foldReport.trials.size(); ++k)
            pooled.emplace(heldOutIndex[k], std::move(foldReport.trials[k]));
    }
    std::vector<snapid::TrialResult> results;
    results.reserve(pooled.size());
    for (auto& [index, result] : pooled) results.push_back(std::move(result));

    ModelValidation validation;
    validation.method = std::to_string(folds) + "-fold cross-validation";
    validation.report = snapid::scoreTrials(std::move(results));
    return validation;
}

} // namespace

std::vector<std::pair<std::string, double>> nodeAccuracies(const snapid::Model& model) {
    std::vector<std::pair<std::string, double>> out;
    for (const snapid::PhaseModel& phase : model.phases)
        for (const snapid::TreeNode* node : phase.tree.internalNodes())
            out.emplace_back(std::string(snapid::phaseKey(phase.phase)) + " node " + std::to_string(node->id),
                             node->looAccuracy);
    return out;
}

ModelValidation validateModel(const snapid::Model& model, const snapid::Dataset& training,
                              const snapid::Dataset* validation, const snapid::TrainingSettings& settings,
                              const snapid::TrainingControl& control, const ValidationOptions& options) {
    ModelValidation result;
    if (validation) {
        throwIfCancelled(control);
        result.method = "validation dataset '" + validation->name + "'";
        result.report = snapid::evaluateModel(model, *validation, options.identify, control.threads, control.cancel);
        throwIfCancelled(control);
        if (result.report.rates.trials == 0)
            throw snapid::DataError("validation dataset '" + validation->name +
                                    "': no labelled trial to validate on (a \"state\" per trial)");
    } else {
        result = crossValidate(training, settings, control, options);
    }
    result.successRate = result.report.rates.combinedRate();
    result.nodeAccuracies = nodeAccuracies(model);
    return result;
}

json validationSummaryJson(const ModelValidation& validation) {
    json nodes = json::array();
    for (const auto& [node, accuracy] : validation.nodeAccuracies)
        nodes.push_back({{"node", node}, {"accuracy", accuracy}});
    return {{"method", validation.method},
            {"success_rate", validation.successRate},
            {"rates", snapid::successRatesJson(validation.report.rates)},
            {"confusion_assembly", snapid::confusionJson(validation.report.assemblyConfusion)},
            {"confusion_final", snapid::confusionJson(validation.report.combinedConfusion)},
            {"node_accuracies", std::move(nodes)}};
}

} // namespace snapid::project
