// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/EmulatedWorld.h"

#include <cmath>
#include <stdexcept>

namespace snapid::emulators {

using snapid::protocol::SensorSample;

EmulatedWorld::EmulatedWorld(const EmulatedWorldSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _world(settings.part, settings.cell) {
    if (!(settings.timeScale > 0.0) || !(settings.controllerPeriod_s > 0.0))
        throw std::invalid_argument("emulated world: timeScale and controllerPeriod_s must be > 0");
    _world.resetPart(settings.trialSeed);
    _world.setSampleCallback([this](const SensorSample& s) { _pendingSamples.push_back(s); });
    _timer.setTimerType(Qt::PreciseTimer);
    _timer.setInterval(std::max(1, static_cast<int>(std::lround(settings.controllerPeriod_s * 1000.0 / settings.timeScale))));
    connect(&_timer, &QTimer::timeout, this, &EmulatedWorld::onTimer);
}

void EmulatedWorld::start() {
    if (_timer.isActive()) return;
    _clock.start();
    _cyclesDue0 = _cyclesRun;
    _timer.start();
}

void EmulatedWorld::stop() { _timer.stop(); }

double EmulatedWorld::time_s() const {
    std::lock_guard<std::recursive_mutex> lock(_mutex);
    return _world.time_s();
}

SensorSample EmulatedWorld::latestRawSample() const {
    std::lock_guard<std::recursive_mutex> lock(_mutex);
    return _world.lastSample();
}

void EmulatedWorld::stepCycles(int cycles) {
    for (int i = 0; i < cycles; ++i) {
        std::vector<SensorSample> samples;
        double t = 0.0;
        {
            std::lock_guard<std::recursive_mutex> lock(_mutex);
            _world.advance(_settings.controllerPeriod_s);
            samples.swap(_pendingSamples);
            t = _world.time_s();
        }
        ++_cyclesRun;
        for (const SensorSample& s : samples) emit sampleReady(s);
        emit cycle(t);
    }
}

void EmulatedWorld::onTimer() {
    // Whole cycles due by the wall clock; each runs the physics of one period and then the
    // controller (cycle()), so the controller never sees more than one period between cycles.
    const double simulated_s = static_cast<double>(_clock.nsecsElapsed()) * 1e-9 * _settings.timeScale;
    const auto due = _cyclesDue0 + static_cast<std::int64_t>(std::floor(simulated_s / _settings.controllerPeriod_s));
    std::int64_t missing = due - _cyclesRun;
    const auto maxCatchUp = std::max<std::int64_t>(1, std::llround(_settings.maxCatchUp_s / _settings.controllerPeriod_s));
    if (missing > maxCatchUp) {
        _cyclesDue0 -= missing - maxCatchUp; // the host stalled: drop that time
        missing = maxCatchUp;
    }
    if (missing > 0) stepCycles(static_cast<int>(missing));
}

} // namespace snapid::emulators
