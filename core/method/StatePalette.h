// SPDX-License-Identifier: Apache-2.0
// The one colour per state (1 success .. 9) that every picture uses: the Studio's views and the
// figures of `snapid plot`. Plain RGB, so the core stays free of Qt.
#pragma once

#include <cstdint>
#include <optional>

namespace snapid {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// The colour of state 1..9 (a qualitative palette readable on white: success green, the eight
/// errors distinct hues); `unlabelledRgb()` for no state or an invalid one.
Rgb stateRgb(std::optional<int> state);

/// Grey: a trial without a (valid) state.
Rgb unlabelledRgb();

} // namespace snapid
