// SPDX-License-Identifier: Apache-2.0
// Test support: a ForceSensor reading the emulated world's raw samples, zeroed in software (what the
// FT300 driver does with the real sensor), so Ur3Arm's StopCondition sees the emulated contact.
#pragma once

#include "cell/ForceSensor.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QObject>

#include <mutex>
#include <utility>
#include <vector>

class EmulatedWorldForceSensor final : public snapid::cell::ForceSensor {
public:
    explicit EmulatedWorldForceSensor(snapid::emulators::EmulatedWorld& world) : _world(world) {
        _connection = QObject::connect(&world, &snapid::emulators::EmulatedWorld::sampleReady, &world,
                                       [this](const snapid::protocol::SensorSample& raw) { onRaw(raw); }, Qt::DirectConnection);
        _last = world.latestRawSample();
    }
    ~EmulatedWorldForceSensor() override { QObject::disconnect(_connection); }

    void zero() override {
        std::lock_guard<std::mutex> lock(_mutex);
        _offset = _lastRaw.wrench;
    }
    Subscription subscribe(SampleCallback callback) override {
        std::lock_guard<std::mutex> lock(_mutex);
        _subscribers.emplace_back(_next, std::move(callback));
        return _next++;
    }
    void unsubscribe(Subscription s) override {
        std::lock_guard<std::mutex> lock(_mutex);
        std::erase_if(_subscribers, [s](const auto& p) { return p.first == s; });
    }
    double now_s() const override { return _world.time_s(); }
    snapid::protocol::SensorSample lastSample() const override {
        std::lock_guard<std::mutex> lock(_mutex);
        return _last;
    }

private:
    void onRaw(const snapid::protocol::SensorSample& raw) {
        std::lock_guard<std::mutex> lock(_mutex);
        _lastRaw = raw;
        _last = raw;
        for (int i = 0; i < 6; ++i) _last.wrench[static_cast<std::size_t>(i)] -= _offset[static_cast<std::size_t>(i)];
        for (auto& [id, callback] : _subscribers) callback(_last);
    }

    snapid::emulators::EmulatedWorld& _world;
    QMetaObject::Connection _connection;
    mutable std::mutex _mutex;
    std::array<double, 6> _offset{};
    snapid::protocol::SensorSample _lastRaw, _last;
    std::vector<std::pair<Subscription, SampleCallback>> _subscribers;
    Subscription _next = 1;
};
