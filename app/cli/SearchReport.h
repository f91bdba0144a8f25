// SPDX-License-Identifier: Apache-2.0
// What the self-calibrating search chose and estimated, and the small-data fallbacks taken, as
// `snapid train` and `snapid inspect` print them.
#pragma once

#include "method/Model.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace snapid::cli {

/// Per phase: "search per node: held-out success 81.2 % +- 3.4 (5 nested folds)", the chosen
/// settings (the tree's, or each node's p, C and gamma), then every training warning.
void printSearch(std::ostream& out, const Model& model);

/// The same as JSON: one object per phase.
nlohmann::json searchSummaryJson(const Model& model);

} // namespace snapid::cli
