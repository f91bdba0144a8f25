// SPDX-License-Identifier: Apache-2.0
// The six force/torque channels, with units and descriptions shared by every view and export.
#pragma once

#include <array>
#include <string_view>

namespace snapid {

constexpr int kChannelCount = 6;

enum class Channel { Fx = 0, Fy, Fz, Tx, Ty, Tz };

struct ChannelInfo {
    std::string_view key;         ///< CSV column name: "fx" ... "tz"
    std::string_view label;       ///< short label: "Fx" ... "Tz"
    std::string_view unit;        ///< "N" or "N m"
    std::string_view description; ///< one line for tooltips and help
};

/// Description of channel `index` (0..5 in the order Fx Fy Fz Tx Ty Tz).
const ChannelInfo& channelInfo(int index);

/// Index of a channel from its key or label ("fz", "Fz"); -1 when unknown.
int channelIndex(std::string_view keyOrLabel);

} // namespace snapid
