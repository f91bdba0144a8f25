// SPDX-License-Identifier: Apache-2.0
// The acceptance gate a candidate model must pass before it is deployed.
#pragma once

#include "project/ModelValidation.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace snapid::project {

struct AcceptanceGate {
    double minValidationSuccess = 0.80; ///< combined success on validation, 0..1
    double nodeFloor = 0.60;            ///< no internal node's eq. (1) accuracy below it, 0..1
};

struct GateVerdict {
    bool passed = false;
    std::vector<std::string> reasons; ///< one line per failure, naming the rate or the node
};

/// Checks `validation` against `gate`; every failing rate and node gives one reason.
GateVerdict checkGate(const ModelValidation& validation, const AcceptanceGate& gate);

/// The "report" of a registry entry: validationSummaryJson plus "gate" {min_validation_success,
/// node_floor, passed, reasons}.
nlohmann::json validationReportJson(const ModelValidation& validation, const AcceptanceGate& gate,
                                    const GateVerdict& verdict);

} // namespace snapid::project
