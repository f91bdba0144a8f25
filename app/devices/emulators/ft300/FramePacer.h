// SPDX-License-Identifier: Apache-2.0
// Keeps an emulator's frame rate right on average although its timer fires late now and then.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace snapid::emulators {

/// Counts the frames due at time t: a QTimer at the frame period drifts and bunches, so each
/// firing sends every frame due since the stream start (at most `maxBurst`, so that a process
/// that was suspended does not flood the line when it wakes).
class FramePacer {
public:
    explicit FramePacer(double rate_Hz = 100.0, int maxBurst = 5)
        : _period_s(1.0 / rate_Hz), _maxBurst(maxBurst) {}

    double period_s() const { return _period_s; }
    /// Restarts the count at `t_s` (the first frame is due at once).
    void restart(double t_s) {
        _start_s = t_s;
        _sent = 0;
    }
    /// Frames to send now; the caller sends them and they count as sent.
    int due(double t_s) {
        const auto total = static_cast<std::int64_t>(std::floor((t_s - _start_s) / _period_s)) + 1;
        auto count = std::clamp<std::int64_t>(total - _sent, 0, _maxBurst);
        if (total - _sent > _maxBurst)
            _sent = total - count; // skip the frames lost while suspended
        _sent += count;
        return static_cast<int>(count);
    }

private:
    double _period_s;
    int _maxBurst;
    double _start_s = 0.0;
    std::int64_t _sent = 0;
};

} // namespace snapid::emulators
