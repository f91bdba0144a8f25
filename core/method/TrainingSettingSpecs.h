// SPDX-License-Identifier: Apache-2.0
// The numeric training settings described once (key, unit, range, default, one-line help): the
// model file's reader validates with these ranges, the CLI builds its training options, their
// --help lines and checks from them, the Studio its spin boxes and tooltips. The default is the
// TrainingSettings initializer.
#pragma once

#include "method/ChoiceSetting.h"
#include "method/SettingSpec.h"
#include "method/TrainingSettings.h"

#include <string_view>
#include <vector>

namespace snapid {

using TrainingSettingSpec = SettingSpec<TrainingSettings>;

/// Every numeric setting, in the order of a model file's "settings".
const std::vector<TrainingSettingSpec>& trainingSettingSpecs();
/// The spec of `key` ("t_span_s"); throws std::out_of_range for an unknown key.
const TrainingSettingSpec& trainingSettingSpec(std::string_view key);

/// Every training setting that is one of a few keys: fpca.method, scope, selection, search.scope,
/// search.guard.
const std::vector<ChoiceSettingInfo>& trainingChoiceSpecs();
/// The choice setting of `key` ("fpca.method"); throws std::out_of_range for an unknown key.
const ChoiceSettingInfo& trainingChoiceSpec(std::string_view key);

} // namespace snapid
