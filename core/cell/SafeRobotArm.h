// The one place every motion passes: a RobotArm decorator that refuses moves outside the safety
// envelope, adds the force/torque abort to every move and latches "stopped, needs the user".
#pragma once

#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/SafetyEnvelope.h"

#include <atomic>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace snapid::cell {

/// Why the safe arm latched.
enum class SafetyStopCause {
    ForceAbort,    ///< |F| reached SafetyLimits::abortForce_N during a motion
    TorqueAbort,   ///< |T| reached SafetyLimits::abortTorque_Nm during a motion
    ArmFault,      ///< the wrapped arm failed during a motion (protective stop, lost connection, ...)
    ArmStopped,    ///< the wrapped arm stopped by itself (not asked to by stop())
    SensorStalled, ///< the sensor stream had a gap longer than SafetyLimits::watchdogTimeout_ms
    Reported,      ///< reportFault() from a driver or the user interface
};

std::string_view safetyStopCauseKey(SafetyStopCause cause); ///< "force-abort" | "torque-abort" | "arm-fault" | "arm-stopped" | "sensor-stalled" | "reported"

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
/// throws SafetyStop while latched; checks the sensor stream is live; refuses (ArmError with the
/// envelope's reason, nothing moved, not latched) a move outside the envelope; tightens the move's
/// StopCondition to the abort limits (the stricter of the caller's and the envelope's); watches
/// every sample during the motion: |F| >= abortForce_N or |T| >= abortTorque_Nm or a sample gap
/// over the watchdog stops the arm, backs it off backOff_mm up (-z) and latches; an ArmError from
/// the wrapped arm or a stop it made by itself latches too. Latched calls throw SafetyStop.
/// stop() passes through (a user's stop, MoveEnd::Stopped, not latched). Thread-safety as RobotArm.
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

private:
    template <class Motion>
    MoveReport guarded(const char* what, Motion&& motion);
    void throwIfLatched() const;
    void latch(SafetyStopCause cause, const std::string& reason);
    void onSample(const SensorSample& sample);
    void backOff(std::string& reason);

    RobotArm& _arm;
    ForceSensor& _sensor;
    SafetyEnvelope _envelope;
    ForceSensor::Subscription _subscription = 0;

    mutable std::mutex _mutex; // guards _latched and _trip
    std::optional<SafetyStopReport> _latched;
    std::optional<SafetyStopReport> _trip; // the abort seen during the running motion
    std::atomic<bool> _inMotion{false};
    std::atomic<bool> _stopRequested{false};
    std::optional<double> _lastSample_s; // time of the previous sample in this motion (under _mutex)
};

/// The envelope of `arm` when it is a SafeRobotArm or a RobotArmDecorator over one, else nullptr
/// (the recovery runner checks its steps and retries against it).
const SafetyEnvelope* safetyEnvelopeOf(const RobotArm& arm);

} // namespace snapid::cell
