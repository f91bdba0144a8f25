// SPDX-License-Identifier: Apache-2.0
// One colour per state (1 success .. 9), shared by every view so a state looks the same everywhere.
#pragma once

#include <QColor>

#include <optional>

namespace snapid::widgets {

/// The colour of state 1..9 (snapid::stateRgb, the palette `snapid plot` uses too); grey when
/// unlabelled or invalid.
QColor stateColor(std::optional<int> state);

} // namespace snapid::widgets
