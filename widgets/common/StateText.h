// SPDX-License-Identifier: Apache-2.0
// A state's label as the views show it: core's stateLabel() with its words translated.
#pragma once

#include <QString>

namespace snapid::widgets {

/// "(1) success", "(2) dx > 0", ...: the same text as snapid::stateLabel() in English, translated
/// when a translator is installed (the offset signs stay symbols).
QString stateLabelText(int state);

} // namespace snapid::widgets
