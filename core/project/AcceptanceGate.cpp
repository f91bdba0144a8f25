// SPDX-License-Identifier: Apache-2.0
#include "project/AcceptanceGate.h"

#include "method/NumberText.h"

namespace snapid::project {

namespace {

// The reasons are kept in the registry's entry.json: '.' whatever the Studio's locale.
std::string percent(double fraction) { return fixedNumberText(100.0 * fraction, 1) + " %"; }

} // namespace

GateVerdict checkGate(const ModelValidation& validation, const AcceptanceGate& gate) {
    GateVerdict verdict;
    if (validation.report.rates.trials == 0)
        verdict.reasons.push_back("no labelled trial was validated (" + validation.method + ")");
    else if (validation.successRate < gate.minValidationSuccess)
        verdict.reasons.push_back("validation success " + percent(validation.successRate) + " (" +
                                  validation.method + ") is below the minimum " +
                                  percent(gate.minValidationSuccess));
    for (const auto& [node, accuracy] : validation.nodeAccuracies)
        if (accuracy < gate.nodeFloor)
            verdict.reasons.push_back(node + ": eq. (1) accuracy " + percent(accuracy) +
                                      " is below the node floor " + percent(gate.nodeFloor));
    verdict.passed = verdict.reasons.empty();
    return verdict;
}

nlohmann::json validationReportJson(const ModelValidation& validation, const AcceptanceGate& gate,
                                    const GateVerdict& verdict) {
    nlohmann::json report = validationSummaryJson(validation);
    report["gate"] = {{"min_validation_success", gate.minValidationSuccess},
                      {"node_floor", gate.nodeFloor},
                      {"passed", verdict.passed},
                      {"reasons", verdict.reasons}};
    return report;
}

} // namespace snapid::project
