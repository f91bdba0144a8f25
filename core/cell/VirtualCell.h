// SPDX-License-Identifier: Apache-2.0
// The virtual cell as devices: one VirtualCellWorld behind a RobotArm, a ForceSensor and a
// CellFixture, run as fast as the CPU goes (batch) or paced to the wall clock (a GUI).
#pragma once

#include "cell/CellFixture.h"
#include "cell/CellTrial.h"
#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/SafeRobotArm.h"
#include "cell/SafetyLimits.h"
#include "cell/VirtualCellWorld.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

namespace snapid::cell {

enum class Pacing {
    Fast,     ///< the physics runs as fast as the CPU goes
    RealTime, ///< motions advance with the wall clock (times timeScale), sleeping between chunks
};

struct VirtualCellOptions {
    Pacing pacing = Pacing::Fast;
    double timeScale = 1.0; ///< RealTime: simulated seconds per wall-clock second
    int chunkSteps = 10;    ///< RealTime: physics steps between sleeps (10 = one sensor period)
    SafetyLimits safety = virtualCellSafetyLimits(); ///< the envelope of safeArm() and devices()
};

class VirtualCell;

/// The virtual UR3: motions are linear moves of the world, run on the calling thread.
class VirtualRobotArm final : public RobotArm {
public:
    explicit VirtualRobotArm(VirtualCell& cell) : _cell(cell) {}
    MoveReport moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) override;
    MoveReport moveRelative(const RelativeMove& delta, const MotionSpeed& speed,
                            const StopCondition& stop = {}) override;
    void hold(double seconds) override;
    void stop() override;
    TaskPose tcpPose() const override;
    std::array<double, 6> jointAngles() const override;

private:
    VirtualCell& _cell;
};

/// The virtual FT300: the world's samples, delivered on the thread that runs the arm's calls.
class VirtualForceSensor final : public ForceSensor {
public:
    explicit VirtualForceSensor(VirtualCell& cell) : _cell(cell) {}
    void zero() override;
    Subscription subscribe(SampleCallback callback) override;
    void unsubscribe(Subscription subscription) override;
    double now_s() const override;
    protocol::SensorSample lastSample() const override;
    double sampleAge_s() const override;
    std::string name() const override { return "virtual FT300"; }

private:
    VirtualCell& _cell;
};

/// Owns the world and its three device faces. The arm's blocking calls run the physics on the
/// calling thread; every other call may come from any thread (the world is locked per chunk).
/// resetPart() restarts the world's clock at 0, so a trial's samples depend only on its seed,
/// not on what ran before (a resumed campaign writes the same bytes as an uninterrupted one).
class VirtualCell final : public CellFixture {
public:
    explicit VirtualCell(const PartDescription& part = PartDescription::fourHookBox(),
                         const VirtualCellSettings& settings = {}, const VirtualCellOptions& options = {});
    VirtualCell(const VirtualCell&) = delete;
    VirtualCell& operator=(const VirtualCell&) = delete;

    /// The bare virtual arm (physics tests, diagnostics): no safety envelope.
    RobotArm& arm() { return _arm; }
    /// The arm behind the safety envelope (SafeRobotArm.h): what the runners get from devices().
    SafeRobotArm& safeArm() { return _safeArm; }
    ForceSensor& sensor() { return _sensor; }
    CellFixture& fixture() { return *this; }
    /// The devices for the campaign and recovery runners: every motion passes the envelope.
    CellDevices devices() { return {_safeArm, _sensor, *this}; }

    /// Switches between fast and paced running (takes effect at the next chunk).
    void setPacing(Pacing pacing, double timeScale = 1.0);
    Pacing pacing() const { return _pacing.load(); }

    void resetPart(std::uint64_t trialSeed) override;
    bool partSeated() const override;

    /// Runs `f(const VirtualCellWorld&)` under the cell's lock: snapshots for a viewer.
    template <class F>
    auto inspect(F&& f) const {
        std::lock_guard<std::recursive_mutex> lock(_mutex);
        return f(_world);
    }
    /// Direct access for single-threaded use (tests, diagnostics): no lock.
    VirtualCellWorld& world() { return _world; }

private:
    friend class VirtualRobotArm;
    friend class VirtualForceSensor;

    MoveReport runMotion(const TaskPose& target, const MotionSpeed& speed, const StopCondition& stop);
    void runSteps(std::int64_t steps);
    void onSample(const protocol::SensorSample& sample);
    void attachCallback();

    mutable std::recursive_mutex _mutex;
    VirtualCellWorld _pristine; // the world as constructed, clock at 0: copied at each resetPart
    VirtualCellWorld _world;
    VirtualRobotArm _arm{*this};
    VirtualForceSensor _sensor{*this};
    std::atomic<Pacing> _pacing;
    std::atomic<double> _timeScale;
    int _chunkSteps = 10;

    std::vector<std::pair<ForceSensor::Subscription, ForceSensor::SampleCallback>> _subscribers;
    ForceSensor::Subscription _nextSubscription = 1;
    std::atomic<bool> _stopRequested{false};
    StopCondition _activeStop;
    MoveEnd _moveEnd = MoveEnd::Completed;
    SafeRobotArm _safeArm; // last: subscribes to _sensor, unsubscribes before _subscribers goes
};

} // namespace snapid::cell
