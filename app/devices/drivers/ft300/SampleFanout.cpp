// SPDX-License-Identifier: Apache-2.0
#include "drivers/ft300/SampleFanout.h"

#include <cmath>

namespace snapid::ft300 {

namespace {
// Raw values sit on the wire grid (0.01 N, 0.001 N m); a difference of two of them should too,
// without floating-point dust (as cell::Ft300Model's zero).
double onGrid(double value, int channel) {
    const double step = channel < 3 ? 0.01 : 0.001;
    return std::round(value / step) * step;
}
} // namespace

SampleFanout::Subscription SampleFanout::subscribe(Callback callback) {
    std::lock_guard lock(_subscriberMutex);
    const Subscription id = _nextSubscription++;
    _subscribers.emplace(id, std::move(callback));
    return id;
}

void SampleFanout::unsubscribe(Subscription subscription) {
    std::lock_guard lock(_subscriberMutex);
    _subscribers.erase(subscription);
}

void SampleFanout::zero() {
    std::lock_guard lock(_stateMutex);
    if (_hasSample)
        _offset = _lastRaw.wrench;
    else
        _zeroPending = true;
}

void SampleFanout::clearZero() {
    std::lock_guard lock(_stateMutex);
    _offset.fill(0.0);
    _zeroPending = false;
}

void SampleFanout::publish(const snapid::protocol::SensorSample& raw) {
    snapid::protocol::SensorSample tared = raw;
    {
        std::lock_guard lock(_stateMutex);
        if (_zeroPending) {
            _offset = raw.wrench;
            _zeroPending = false;
        }
        _lastRaw = raw;
        _hasSample = true;
        for (int c = 0; c < 6; ++c)
            tared.wrench[c] = onGrid(raw.wrench[c] - _offset[c], c);
    }
    std::lock_guard lock(_subscriberMutex);
    for (const auto& [id, callback] : _subscribers)
        callback(tared);
}

snapid::protocol::SensorSample SampleFanout::lastSample() const {
    std::lock_guard lock(_stateMutex);
    snapid::protocol::SensorSample tared = _lastRaw;
    if (_hasSample)
        for (int c = 0; c < 6; ++c)
            tared.wrench[c] = onGrid(_lastRaw.wrench[c] - _offset[c], c);
    return tared;
}

bool SampleFanout::hasSample() const {
    std::lock_guard lock(_stateMutex);
    return _hasSample;
}

void SampleFanout::setFaultHandler(snapid::cell::FaultHandler handler) {
    std::lock_guard lock(_handlerMutex);
    _faultHandler = std::move(handler);
}

void SampleFanout::reportFault(snapid::cell::SafetyStopCause cause, const std::string& text) {
    std::lock_guard lock(_handlerMutex);
    if (_faultHandler)
        _faultHandler(cause, text);
}

} // namespace snapid::ft300
