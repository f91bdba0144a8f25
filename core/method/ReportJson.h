// SPDX-License-Identifier: Apache-2.0
// JSON views of decisions, evaluation reports and tree summaries (for --json and the run log).
#pragma once

#include "method/Evaluation.h"
#include "method/Identifier.h"
#include "method/Model.h"

#include <nlohmann/json.hpp>

namespace snapid {

nlohmann::json phasePathJson(const PhasePath& path);
nlohmann::json decisionJson(const Decision& decision);
nlohmann::json successRatesJson(const SuccessRates& rates);
nlohmann::json confusionJson(const ConfusionMatrix& confusion);
/// Trials (id, state, assembly_state, probed, path details), rates and confusion matrices.
nlohmann::json evaluationJson(const EvaluationReport& report);
/// Per phase: t_span and the internal nodes (id, component, states, accuracies, samples).
nlohmann::json treeSummaryJson(const Model& model);

} // namespace snapid
