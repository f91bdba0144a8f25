// SPDX-License-Identifier: Apache-2.0
// A force/torque channel's label and unit as the views show them (core's channelInfo()).
#pragma once

#include <QString>

namespace snapid::widgets {

/// "Fx" ... "Tz" for channels 0..5 (clamped).
QString channelLabelText(int channel);
/// "N" or "N m".
QString channelUnitText(int channel);

} // namespace snapid::widgets
