// SPDX-License-Identifier: Apache-2.0
// The clock the FT300 drivers stamp samples with: steady (never jumps), seconds, process-wide.
#pragma once

#include <chrono>

namespace snapid::ft300 {

/// Seconds on std::chrono::steady_clock. One clock for every driver in the process, so samples of
/// different devices compare directly; unaffected by changes of the wall-clock time.
inline double steadyClockNow_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace snapid::ft300
