// SPDX-License-Identifier: Apache-2.0
// The settings a project keeps in project.json "settings", shared by the Studio's retrain
// workflow and `snapid models deploy`: the training settings ("training", the keys of a model
// file's "settings"), the acceptance gate ("acceptance_gate"), the validation dataset
// ("validation_dataset") and the t_span recommendation's target ("retrain").
#pragma once

#include "project/AcceptanceGate.h"

#include "method/SettingSpec.h"
#include "method/TrainingSettings.h"

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace snapid::project {

struct ProjectSettings {
    TrainingSettings training;
    AcceptanceGate gate;           ///< a candidate is deployed without asking only when it passes
    std::string validationDataset; ///< empty: cross-validation over the training data
    double recommendTarget = 0.95; ///< assembly-only success "Recommend t_span" must reach
};

using ProjectSettingSpec = SettingSpec<ProjectSettings>;

/// The numeric settings besides the training ones: "acceptance_gate.min_validation_success"
/// (option --min-success), "acceptance_gate.node_floor" (--node-floor), "retrain.recommend_target"
/// (--target).
const std::vector<ProjectSettingSpec>& projectSettingSpecs();
/// The spec of `key`; throws std::out_of_range for an unknown key.
const ProjectSettingSpec& projectSettingSpec(std::string_view key);

/// Stores `settings` into the project's settings object (keys "training", "acceptance_gate",
/// "validation_dataset", "retrain"); other keys are left alone.
void storeProjectSettings(nlohmann::json& projectSettings, const ProjectSettings& settings);
/// Reads them back leniently, so a hand-edited project.json never stops the Studio from opening:
/// what is missing keeps its default, a value its description (or the model file's reader, for
/// "training") rejects keeps its default and is named in `problems`
/// ("project settings: training.folds: expected an integer >= 2, got 1").
ProjectSettings loadProjectSettings(const nlohmann::json& projectSettings,
                                    std::vector<std::string>* problems = nullptr);

/// The "training" object read as loadProjectSettings does.
TrainingSettings trainingSettingsFromProject(const nlohmann::json& training,
                                             std::vector<std::string>* problems = nullptr);

} // namespace snapid::project
