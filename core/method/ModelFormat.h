// The model file: versioned JSON, validated on load with messages that name the field.
#pragma once

#include "method/Model.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace snapid {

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
