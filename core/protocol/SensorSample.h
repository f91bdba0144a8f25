// SPDX-License-Identifier: Apache-2.0
// One reading of a 6-axis force/torque sensor, as every ForceSensor delivers it.
#pragma once

#include <array>

namespace snapid::protocol {

/// One reading: host timestamp (s), Fx Fy Fz (N) Tx Ty Tz (N m) after the software zero.
struct SensorSample {
    double t_s = 0.0;
    std::array<double, 6> wrench{};
    bool saturated = false;  ///< a raw channel hit the range limit
};

} // namespace snapid::protocol
