// SPDX-License-Identifier: Apache-2.0
// Detects a stalled sensor stream: no frame for longer than a bound (default 50 ms, issue 4).
#pragma once

#include <optional>

namespace snapid::protocol {

/// Tells whether a stream has gone quiet. Times are on the caller's clock (s). Before start()
/// the detector is disarmed and never reports a stall.
class StreamStallDetector {
public:
    explicit StreamStallDetector(double timeout_s = 0.050) : _timeout_s(timeout_s) {}

    double timeout_s() const { return _timeout_s; }

    /// Arms the detector at `t_s` (stream started): a stall is reported if no frame follows within
    /// the timeout.
    void start(double t_s) { _lastFrame_s = t_s; }
    /// Disarms it (stream stopped on purpose).
    void stop() { _lastFrame_s.reset(); }
    /// Records a decoded frame at `t_s`.
    void frameReceived(double t_s) { _lastFrame_s = t_s; }

    /// True when armed and more than timeout_s() has passed since the last frame (or the start).
    bool isStalled(double t_s) const { return _lastFrame_s && t_s - *_lastFrame_s > _timeout_s; }
    /// Time since the last frame (or the start) at `t_s`; empty when disarmed.
    std::optional<double> silence_s(double t_s) const {
        if (!_lastFrame_s)
            return std::nullopt;
        return t_s - *_lastFrame_s;
    }

private:
    double _timeout_s;
    std::optional<double> _lastFrame_s;
};

} // namespace snapid::protocol
