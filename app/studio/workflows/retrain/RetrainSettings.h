// SPDX-License-Identifier: Apache-2.0
// What the retrain workflow keeps in the project (project.json "settings"): the training
// settings ("training", the same keys as a model file's "settings"), the acceptance gate
// ("acceptance_gate") and the validation dataset ("validation_dataset").
#pragma once

#include "method/TrainingSettings.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace snapid::studio {

/// The user's acceptance gate: a candidate is deployed without asking only when its validation
/// success reaches minValidationSuccess and no tree node's eq. (1) accuracy is below nodeFloor.
struct GateSettings {
    double minValidationSuccess = 0.80;
    double nodeFloor = 0.60;
};

struct RetrainSettings {
    TrainingSettings training;
    GateSettings gate;
    std::string validationDataset;   ///< empty: cross-validation over the training data
    double recommendTarget = 0.95;   ///< assembly-only success "Recommend t_span" must reach
};

/// The defaults of a new project: the core's, with the paper's t_span.
RetrainSettings defaultRetrainSettings();

/// The TrainingSettings as JSON: snapid::trainingSettingsJson (a model file's "settings" object).
nlohmann::json trainingSettingsToJson(const TrainingSettings& settings);
/// Reads what trainingSettingsToJson wrote, leniently, with the model file's validation
/// (snapid::trainingSettingsFromJson): missing keys keep their defaults; a key the model reader
/// rejects is skipped and named in `problems` ("training.folds: expected an integer >= 2, got 1").
TrainingSettings trainingSettingsFromJson(const nlohmann::json& json, std::vector<std::string>* problems = nullptr);

/// Stores `settings` into the project's settings object (keys "training", "acceptance_gate",
/// "validation_dataset", "retrain"); other keys are left alone.
void storeRetrainSettings(nlohmann::json& projectSettings, const RetrainSettings& settings);
/// Reads them back (defaults for what is missing; problems as above).
RetrainSettings loadRetrainSettings(const nlohmann::json& projectSettings, std::vector<std::string>* problems = nullptr);

} // namespace snapid::studio
