// SPDX-License-Identifier: Apache-2.0
#include "method/Channel.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

namespace snapid {

namespace {
const std::array<ChannelInfo, kChannelCount> kChannels{{
    {"fx", "Fx", "N", "force along x (lateral, the dx offset direction)"},
    {"fy", "Fy", "N", "force along y (lateral)"},
    {"fz", "Fz", "N", "force along z (the insertion direction)"},
    {"tx", "Tx", "N m", "torque about x"},
    {"ty", "Ty", "N m", "torque about y"},
    {"tz", "Tz", "N m", "torque about z (the dtheta_z offset axis)"},
}};
} // namespace

const ChannelInfo& channelInfo(int index) {
    if (index < 0 || index >= kChannelCount)
        throw std::out_of_range("channel index " + std::to_string(index) + " is not in 0..5");
    return kChannels[static_cast<size_t>(index)];
}

int channelIndex(std::string_view keyOrLabel) {
    std::string lower(keyOrLabel);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (int i = 0; i < kChannelCount; ++i)
        if (kChannels[static_cast<size_t>(i)].key == lower) return i;
    return -1;
}

} // namespace snapid
