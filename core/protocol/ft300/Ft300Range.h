// SPDX-License-Identifier: Apache-2.0
// The FT300's rated range, and the test every stream decoder uses to flag a saturated reading.
#pragma once

#include <array>
#include <cmath>

namespace snapid::protocol {

/// Rated range of the FT300 (docs/protocols.md §6.7: +-300 N, +-30 N m), the same limits Ft300Model
/// clips at. A reading at or beyond the range on any channel is flagged saturated.
struct Ft300Range {
    double force_N = 300.0;
    double torque_Nm = 30.0;

    /// True when any of Fx Fy Fz reaches force_N or any of Mx My Mz reaches torque_Nm in magnitude.
    bool saturates(const std::array<double, 6>& wrench) const {
        for (int c = 0; c < 3; ++c)
            if (std::abs(wrench[c]) >= force_N)
                return true;
        for (int c = 3; c < 6; ++c)
            if (std::abs(wrench[c]) >= torque_Nm)
                return true;
        return false;
    }
};

} // namespace snapid::protocol
