// SPDX-License-Identifier: Apache-2.0
// When an emulator injects a fault or executes a stop, on the machine's monotonic clock (the one
// std::chrono::steady_clock reads in every process): the fault tests measure the time from a
// fault's onset to the stop command from these log lines.
#pragma once

#include <QString>

#include <chrono>

namespace snapid::emulators {

inline QString monotonicStamp() {
    const double t_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    return QStringLiteral("(monotonic %1 s)").arg(t_s, 0, 'f', 6);
}

} // namespace snapid::emulators
