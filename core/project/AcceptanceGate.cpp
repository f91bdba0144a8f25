#include "project/AcceptanceGate.h"

#include <cstdio>

namespace snapid::project {

namespace {

std::string percent(double fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
    return text;
}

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
