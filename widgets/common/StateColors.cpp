// SPDX-License-Identifier: Apache-2.0
#include "common/StateColors.h"

#include "method/StatePalette.h"

namespace snapid::widgets {

QColor stateColor(std::optional<int> state) {
    const Rgb c = stateRgb(state);
    return QColor(c.r, c.g, c.b);
}

} // namespace snapid::widgets
