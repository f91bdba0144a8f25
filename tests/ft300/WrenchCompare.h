// SPDX-License-Identifier: Apache-2.0
// Test helper: comparing and printing 6-axis readings.
#pragma once

#include <QString>

#include <array>
#include <cmath>

using Wrench = std::array<double, 6>;

inline bool sameWrench(const Wrench& a, const Wrench& b, double tolerance = 1e-9) {
    for (int c = 0; c < 6; ++c)
        if (std::abs(a[c] - b[c]) > tolerance) return false;
    return true;
}

inline QString show(const Wrench& w) {
    return QStringLiteral("(%1, %2, %3, %4, %5, %6)").arg(w[0]).arg(w[1]).arg(w[2]).arg(w[3]).arg(w[4]).arg(w[5]);
}
