// SPDX-License-Identifier: Apache-2.0
// The emulated cell's one physical truth: a VirtualCellWorld advanced with the wall clock, moved by
// the UR3 emulator and read by the FT300 emulator.
#pragma once

#include "cell/PartDescription.h"
#include "protocol/SensorSample.h"
#include "cell/VirtualCellWorld.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <cstdint>
#include <mutex>
#include <vector>

namespace snapid::emulators {

struct EmulatedWorldSettings {
    snapid::cell::PartDescription part = snapid::cell::PartDescription::fourHookBox();
    snapid::cell::VirtualCellSettings cell;
    std::uint64_t trialSeed = 1;
    double timeScale = 1.0;           ///< simulated seconds per wall-clock second
    double controllerPeriod_s = 0.008; ///< one UR controller cycle (CB3 125 Hz; e-Series 0.002)
    /// After a longer stall of the host the world skips time instead of running the missed cycles in
    /// a burst (a burst would age the client's heartbeats without reading them: a false watchdog).
    double maxCatchUp_s = 0.025;
};

/// Owns one VirtualCellWorld and advances it, one controller cycle at a time, to follow the wall
/// clock (times timeScale) from start(). Lives on one thread (its event loop runs the timer);
/// latestRawSample(), time_s() and inspect() may be called from any thread.
///
/// For the FT300 emulator: connect to sampleReady() (one signal per 100 Hz sensor sample, emitted on
/// the world's thread) or poll latestRawSample(). Samples are raw: the world itself is never
/// zeroed, a driver zeroes in software as on the real sensor.
class EmulatedWorld : public QObject {
    Q_OBJECT
public:
    explicit EmulatedWorld(const EmulatedWorldSettings& settings = {}, QObject* parent = nullptr);

    const EmulatedWorldSettings& settings() const { return _settings; }
    double controllerPeriod_s() const { return _settings.controllerPeriod_s; }

    /// Starts following the wall clock (idempotent); stop() freezes the world.
    void start();
    void stop();
    bool isRunning() const { return _timer.isActive(); }

    /// The world clock (s), the clock of SensorSample::t_s and of the RTDE timestamp.
    double time_s() const;
    /// The newest sensor sample before any software zero. Thread-safe.
    snapid::protocol::SensorSample latestRawSample() const;

    /// Runs f(const VirtualCellWorld&) under the world's lock (any thread).
    template <class F>
    auto inspect(F&& f) const {
        std::lock_guard<std::recursive_mutex> lock(_mutex);
        return f(_world);
    }
    /// Runs f(VirtualCellWorld&) under the world's lock: for the robot emulator (world's thread).
    template <class F>
    auto modify(F&& f) {
        std::lock_guard<std::recursive_mutex> lock(_mutex);
        return f(_world);
    }

    /// Advances by whole controller cycles now, without the wall clock (tests, single-stepping).
    void stepCycles(int cycles);

signals:
    /// One raw 100 Hz sensor sample (emitted on the world's thread, outside the lock).
    void sampleReady(const snapid::protocol::SensorSample& raw);
    /// One controller cycle of physics has run; `t_s` is the world time after it.
    void cycle(double t_s);

private:
    void onTimer();

    EmulatedWorldSettings _settings;
    mutable std::recursive_mutex _mutex;
    snapid::cell::VirtualCellWorld _world;
    std::vector<snapid::protocol::SensorSample> _pendingSamples; // filled during advance (under lock)
    QTimer _timer;
    QElapsedTimer _clock;
    std::int64_t _cyclesDue0 = 0;   // cycles already run when the clock started
    std::int64_t _cyclesRun = 0;
};

} // namespace snapid::emulators
