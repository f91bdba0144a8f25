// SPDX-License-Identifier: Apache-2.0
#include "ftplot/SampleBuffer.h"

#include <algorithm>

namespace snapid::widgets {

SampleBuffer::SampleBuffer(double capacitySeconds, std::size_t maxSamples)
    : _capacity_s(std::max(0.1, capacitySeconds)), _maxSamples(std::max<std::size_t>(16, maxSamples)) {}

void SampleBuffer::setCapacitySeconds(double seconds) {
    _capacity_s = std::max(0.1, seconds);
    trim();
}

void SampleBuffer::append(const protocol::SensorSample& sample) {
    if (!_entries.empty()) {
        const double interval = sample.t_s - _lastSensor_s;
        if (interval > 0.0) {
            _period_s = std::min(interval, 1.0);
        } else {
            // The sensor's clock restarted (or repeated a stamp): continue one period on.
            _offset_s = _entries.back().t_s + _period_s - sample.t_s;
        }
    }
    _lastSensor_s = sample.t_s;
    Entry e;
    e.t_s = sample.t_s + _offset_s;
    for (int c = 0; c < 6; ++c) e.wrench[static_cast<size_t>(c)] = static_cast<float>(sample.wrench[static_cast<size_t>(c)]);
    _entries.push_back(e);
    trim();
}

void SampleBuffer::clear() {
    _entries.clear();
    _offset_s = 0.0;
    _lastSensor_s = 0.0;
}

std::size_t SampleBuffer::lowerBound(double t_s) const {
    const auto it = std::lower_bound(_entries.begin(), _entries.end(), t_s,
                                     [](const Entry& e, double t) { return e.t_s < t; });
    return static_cast<std::size_t>(it - _entries.begin());
}

void SampleBuffer::trim() {
    if (_entries.empty()) return;
    const double oldest = _entries.back().t_s - _capacity_s;
    while (!_entries.empty() && (_entries.front().t_s < oldest || _entries.size() > _maxSamples)) _entries.pop_front();
}

} // namespace snapid::widgets
