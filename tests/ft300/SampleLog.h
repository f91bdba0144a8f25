// SPDX-License-Identifier: Apache-2.0
// Test helper: collects the samples a ForceSensor delivers on its I/O thread.
#pragma once

#include "cell/ForceSensor.h"

#include <mutex>
#include <vector>

/// Subscribes for its lifetime; thread-safe snapshot of what arrived.
class SampleLog {
public:
    explicit SampleLog(snapid::cell::ForceSensor& sensor) : _sensor(sensor) {
        _subscription = sensor.subscribe([this](const snapid::protocol::SensorSample& sample) {
            std::lock_guard lock(_mutex);
            _samples.push_back(sample);
        });
    }
    ~SampleLog() { _sensor.unsubscribe(_subscription); }
    SampleLog(const SampleLog&) = delete;
    SampleLog& operator=(const SampleLog&) = delete;

    std::size_t count() const {
        std::lock_guard lock(_mutex);
        return _samples.size();
    }
    std::vector<snapid::protocol::SensorSample> samples() const {
        std::lock_guard lock(_mutex);
        return _samples;
    }
    snapid::protocol::SensorSample last() const {
        std::lock_guard lock(_mutex);
        return _samples.empty() ? snapid::protocol::SensorSample{} : _samples.back();
    }

private:
    snapid::cell::ForceSensor& _sensor;
    snapid::cell::ForceSensor::Subscription _subscription = 0;
    mutable std::mutex _mutex;
    std::vector<snapid::protocol::SensorSample> _samples;
};
