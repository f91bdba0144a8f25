// SPDX-License-Identifier: Apache-2.0
// Option sets shared by several commands: training settings and identification settings.
#pragma once

#include "CommandLine.h"

#include "method/Identifier.h"
#include "method/SettingSpec.h"
#include "method/TrainingSettings.h"

#include <vector>

namespace snapid::cli {

/// --t-span --probe-t-span --components --fpca --fpca-scope --selection --folds --C --gamma
/// --grid-search --basis-size --roughness --seed --threads
std::vector<OptionSpec> trainingOptions();
/// The settings named on the command line; `readTSpan` false leaves --t-span to the caller.
TrainingSettings trainingSettingsFrom(const CommandLine& cl, bool readTSpan = true);
int threadsFrom(const CommandLine& cl);
/// The value of the option of a described setting (info.option given), checked against its range:
/// UsageError "option --min-success: expected a number in [0, 1], got 80".
double settingOptionValue(const CommandLine& cl, const SettingInfo& info);

/// --policy --score-threshold --accuracy-threshold --probability-threshold (any of them: the
/// model's chosen rules are not used)
std::vector<OptionSpec> identifyOptions();
IdentifySettings identifySettingsFrom(const CommandLine& cl);

/// Concatenation helper for option lists.
std::vector<OptionSpec> operator+(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b);

} // namespace snapid::cli
