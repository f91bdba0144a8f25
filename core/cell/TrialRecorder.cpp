// SPDX-License-Identifier: Apache-2.0
#include "cell/TrialRecorder.h"

#include <algorithm>

namespace snapid::cell {

TrialRecorder::TrialRecorder(ForceSensor& sensor) : _sensor(sensor) {
    _subscription = _sensor.subscribe([this](const protocol::SensorSample& s) { take(s); });
}

TrialRecorder::~TrialRecorder() { _sensor.unsubscribe(_subscription); }

void TrialRecorder::start(double t0_s) {
    std::lock_guard<std::mutex> lock(_mutex);
    _t0 = t0_s;
    _profile = snapid::Profile{};
    _active = true;
}

snapid::Profile TrialRecorder::stop() {
    std::lock_guard<std::mutex> lock(_mutex);
    _active = false;
    return std::move(_profile);
}

bool TrialRecorder::recording() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _active;
}

double TrialRecorder::peakFz_N() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _peakFz;
}

void TrialRecorder::resetPeak() {
    std::lock_guard<std::mutex> lock(_mutex);
    _peakFz = 0.0;
}

void TrialRecorder::take(const protocol::SensorSample& s) {
    std::lock_guard<std::mutex> lock(_mutex);
    _peakFz = std::max(_peakFz, s.wrench[2]);
    if (!_active || s.t_s < _t0) return;
    const double t = s.t_s - _t0;
    if (!_profile.t.empty() && t <= _profile.t.back()) return;
    _profile.t.push_back(t);
    for (int c = 0; c < 6; ++c) _profile.channels[c].push_back(s.wrench[c]);
}

} // namespace snapid::cell
