// SPDX-License-Identifier: Apache-2.0
// The model file: versioned JSON, validated on load with messages that name the field.
#pragma once

#include "method/Model.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace snapid {

/// The "format" of every model file.
constexpr std::string_view kModelFormatName = "snapid-model";

/// A model file's "settings" object (docs/formats.md, "Model file"): the one writer of these keys,
/// also used for the training settings a project keeps.
nlohmann::json trainingSettingsJson(const TrainingSettings& settings);

/// Reads and validates a "settings" object as modelFromJson does. Throws DataError
/// "WHERE: PATH.folds: expected an integer >= 2, got 1" (`path` names the object, e.g. "settings").
TrainingSettings trainingSettingsFromJson(const nlohmann::json& settings, const std::string& where,
                                          const std::string& path = "settings");

/// A tree's reliability and out-of-fold decision counts as the model file writes them (also the
/// `--json` views of them).
nlohmann::json reliabilityJson(const Reliability& reliability);
nlohmann::json heldOutCountsJson(const HeldOutCounts& counts);

/// The JSON document of a model (schema kModelSchemaVersion).
nlohmann::json modelToJson(const Model& model);

/// Parses and validates a model document. `where` prefixes messages (usually the file name).
/// Throws DataError naming the field path, e.g.
/// "model.json: phases[0].tree.nodes[3].classifier.svm.coefficients: expected 12 numbers, got 11".
Model modelFromJson(const nlohmann::json& document, const std::string& where);

/// Writes the model file atomically.
void saveModel(const Model& model, const std::filesystem::path& file);

/// Reads and validates a model file; a JSON syntax error names the file and line.
Model loadModel(const std::filesystem::path& file);

} // namespace snapid
