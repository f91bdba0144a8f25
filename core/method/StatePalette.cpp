// SPDX-License-Identifier: Apache-2.0
#include "method/StatePalette.h"

#include "method/State.h"

#include <array>

namespace snapid {

Rgb stateRgb(std::optional<int> state) {
    // Success is green, the eight errors take distinct hues (dx sign groups stay apart in hue).
    static constexpr std::array<Rgb, kStateCount> palette = {{
        {0x2c, 0xa0, 0x2c}, // 1 success
        {0x1f, 0x77, 0xb4}, // 2
        {0xff, 0x7f, 0x0e}, // 3
        {0xd6, 0x27, 0x28}, // 4
        {0x94, 0x67, 0xbd}, // 5
        {0x8c, 0x56, 0x4b}, // 6
        {0xe3, 0x77, 0xc2}, // 7
        {0x17, 0xbe, 0xcf}, // 8
        {0xbc, 0xbd, 0x22}, // 9
    }};
    if (!state || !isValidState(*state)) return unlabelledRgb();
    return palette[static_cast<std::size_t>(*state - 1)];
}

Rgb unlabelledRgb() { return {0x7f, 0x7f, 0x7f}; }

} // namespace snapid
