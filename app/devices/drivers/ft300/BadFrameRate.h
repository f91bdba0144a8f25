// SPDX-License-Identifier: Apache-2.0
// Too many bad frames: a CRC or garbage rate that means the readings cannot be trusted.
#pragma once

#include <cstdint>
#include <deque>
#include <utility>

namespace snapid::ft300 {

/// Counts bad frames (a wrong CRC, a malformed tuple, line noise) over the last second. One now
/// and then is noise a driver resynchronises over; more than kMaxPerSecond (10 % of the FT300's
/// 100 frames a second) is a faulty cable, converter or stream, and latches a safety stop.
class BadFrameRate {
public:
    static constexpr std::uint64_t kMaxPerSecond = 10;

    /// Starts a new window; `total` is the count so far (bad frames before now are not counted).
    void reset(std::uint64_t total = 0) {
        _events.clear();
        _before = total;
    }
    /// `total` bad frames so far at `t_s`; true once when the last second holds too many (the
    /// (kMaxPerSecond + 1)-th bad frame within one second trips it).
    bool exceeded(std::uint64_t total, double t_s) {
        _events.emplace_back(t_s, total);
        while (t_s - _events.front().first > 1.0) {
            _before = _events.front().second; // counted before the window
            _events.pop_front();
        }
        const bool over = total - _before > kMaxPerSecond;
        const bool first = over && !_reported;
        _reported = over;
        return first;
    }
    /// The bad frames within the last second, as counted by the last exceeded() call.
    std::uint64_t lastSecond() const { return _events.empty() ? 0 : _events.back().second - _before; }

private:
    std::deque<std::pair<double, std::uint64_t>> _events;
    std::uint64_t _before = 0; ///< the total before the window's first bad frame
    bool _reported = false;
};

} // namespace snapid::ft300
