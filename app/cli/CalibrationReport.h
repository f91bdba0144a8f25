// SPDX-License-Identifier: Apache-2.0
// Plain-text and JSON views of the self-calibration: the chosen identification rules with their
// out-of-fold counts, and each tree's calibration and reliability.
#pragma once

#include "method/Evaluation.h"
#include "method/Model.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace snapid::cli {

/// The chosen rules and the calibration of each tree as stored in `model` (train, inspect).
void printSelfCalibration(std::ostream& out, const Model& model);
nlohmann::json selfCalibrationJson(const Model& model);

/// Per tree: Brier score and log loss raw and calibrated, and the calibrated reliability bins,
/// on a labelled dataset (`title` names it).
void printTreeReliability(std::ostream& out, const std::vector<TreeReliability>& trees, const char* title);
nlohmann::json treeReliabilityJson(const std::vector<TreeReliability>& trees);

} // namespace snapid::cli
