// SPDX-License-Identifier: Apache-2.0
// The JSON form of the procedure settings and the safety limits, shared by campaign.json (every
// field written and required: a resumed campaign runs exactly the stored procedure) and the cell
// description (any field may be left out and takes the default).
#pragma once

#include "cell/SafetyLimits.h"
#include "cell/TrialProcedure.h"
#include "method/JsonField.h"

#include <nlohmann/json.hpp>

namespace snapid::cell {

nlohmann::json procedureSettingsJson(const TrialProcedureSettings& settings);
/// Reads the fields of `fields`; absent ones take the value in `defaults`, or, with `requireAll`,
/// throw. Unknown keys throw (a misspelt setting must not be ignored).
TrialProcedureSettings procedureSettingsFromJson(snapid::JsonField fields, const TrialProcedureSettings& defaults,
                                                 bool requireAll);

nlohmann::json safetyLimitsJson(const SafetyLimits& limits);
/// As procedureSettingsFromJson; also checks every limit is positive (maxRetries >= 0).
SafetyLimits safetyLimitsFromJson(snapid::JsonField fields, const SafetyLimits& defaults, bool requireAll);

} // namespace snapid::cell
