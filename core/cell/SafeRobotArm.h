// SPDX-License-Identifier: Apache-2.0
// The one place every motion passes: a RobotArm decorator that refuses moves outside the safety
// envelope, adds the force/torque abort to every move and latches "stopped, needs the user".
#pragma once

#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/SafetyStopCause.h"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

namespace snapid::cell {

/// The latched state: what happened, in one line a user understands.
struct SafetyStopReport {
    SafetyStopCause cause = SafetyStopCause::Reported;
    std::string reason;
};

/// Thrown by SafeRobotArm when it stops the arm or is stopped: the arm needs the user
/// (SafeRobotArm::acknowledge()) before it moves again. A refused move throws a plain ArmError.
class SafetyStop : public ArmError {
public:
    using ArmError::ArmError;
};

/// Wraps any RobotArm and its ForceSensor. Each motion call (moveToStartPose, moveRelative, hold):
/// throws SafetyStop while latched; refuses a motion when the newest sample is older than the
/// watchdog; refuses (ArmError with the envelope's reason, nothing moved, not latched) a move
/// outside the envelope; tightens the move's StopCondition to the abort limits. While the motion
/// runs, a watchdog thread checks the newest sample's age every 2 ms, whether samples arrive or
/// not, and every sample is checked: a stale sensor, |F| >= abortForce_N, |T| >= abortTorque_Nm
/// or a saturated channel latch at once and stop the wrapped arm. A fault reported from outside
/// (reportFault: a driver's thread or the user interface) or thrown by the wrapped arm latches
/// through the same path. After a force, torque or saturation stop the arm backs off backOff_mm
/// up (-z) if the envelope allows it. Latched calls throw SafetyStop until acknowledge().
/// moveToStartPose from below the start height, when it is more than a straight -z retreat, first
/// retreats straight up to 1 mm above the start height (a checked relative move), then moves there.
/// stop() ends the running motion (MoveEnd::Stopped, not latched); a stop() that arrives while no
/// motion runs is kept and ends the next motion at once, so no stop is lost between two moves.
/// Thread-safety as RobotArm.
class SafeRobotArm final : public RobotArm {
public:
    SafeRobotArm(RobotArm& arm, ForceSensor& sensor, const SafetyEnvelope& envelope);
    ~SafeRobotArm() override;
    SafeRobotArm(const SafeRobotArm&) = delete;
    SafeRobotArm& operator=(const SafeRobotArm&) = delete;

    MoveReport moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) override;
    MoveReport moveRelative(const RelativeMove& delta, const MotionSpeed& speed,
                            const StopCondition& stop = {}) override;
    void hold(double seconds) override;
    void stop() override;
    TaskPose tcpPose() const override;
    std::array<double, 6> jointAngles() const override;

    const SafetyEnvelope& envelope() const { return _envelope; }
    RobotArm& wrapped() { return _arm; }

    /// True from a safety stop until acknowledge().
    bool needsUser() const;
    /// The latched stop, if any.
    std::optional<SafetyStopReport> safetyStop() const;
    /// The user's acknowledgement: clears the latch so motion may resume. Only ever call this on
    /// an explicit user action, never automatically.
    void acknowledge();
    /// Latches from outside (a driver's protective stop or lost connection, an emergency stop in
    /// the user interface) and stops the wrapped arm. Thread-safe.
    void reportFault(SafetyStopCause cause, const std::string& what);
    /// Drops a stop() that no motion has consumed yet (a new run starts on the user's command).
    void clearPendingStop() { _stopPending = false; }

private:
    template <class Motion>
    MoveReport guarded(const char* what, Motion&& motion);
    MoveReport afterMotion(const char* what, const MoveReport& report);
    void throwIfLatched() const;
    bool latch(SafetyStopCause cause, const std::string& reason);
    std::string latchedReason() const;
    void onSample(const protocol::SensorSample& sample);
    std::optional<std::string> staleSensor(const char* when) const;
    void watchdogLoop();
    void startWatchdog();
    void backOff(std::string& reason);

    RobotArm& _arm;
    ForceSensor& _sensor;
    SafetyEnvelope _envelope;
    ForceSensor::Subscription _subscription = 0;

    mutable std::mutex _mutex; // guards _latched
    std::optional<SafetyStopReport> _latched;
    std::atomic<bool> _inMotion{false};
    std::atomic<const char*> _motion{""}; // what the running motion is, for the messages
    std::atomic<bool> _stopPending{false}; // a user's stop() not yet consumed by a motion

    std::mutex _watchMutex; // guards _quit and the watchdog's start
    std::condition_variable _wake;
    bool _quit = false;
    std::thread _watchdog; // started at the first motion
};

/// The envelope of `arm` when it is a SafeRobotArm or a RobotArmDecorator over one, else nullptr
/// (the recovery runner checks its steps and retries against it).
const SafetyEnvelope* safetyEnvelopeOf(const RobotArm& arm);

} // namespace snapid::cell
