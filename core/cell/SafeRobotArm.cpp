#include "cell/SafeRobotArm.h"
#include "method/NumberText.h"

#include "cell/RobotArmDecorator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace snapid::cell {

namespace {

double norm3(const std::array<double, 6>& w, int first) {
    return std::sqrt(w[first] * w[first] + w[first + 1] * w[first + 1] + w[first + 2] * w[first + 2]);
}

// Safety-stop reports are shown, logged and stored: '.' whatever the locale.
std::string number(double v, const char* format = "%.1f") { return snapid::formatNumbers(format, v); }

// The stricter of the caller's limit (0 = none) and the envelope's.
double stricter(double requested, double envelope) { return requested > 0.0 ? std::min(requested, envelope) : envelope; }

} // namespace

std::string_view safetyStopCauseKey(SafetyStopCause cause) {
    switch (cause) {
    case SafetyStopCause::ForceAbort: return "force-abort";
    case SafetyStopCause::TorqueAbort: return "torque-abort";
    case SafetyStopCause::ArmFault: return "arm-fault";
    case SafetyStopCause::ArmStopped: return "arm-stopped";
    case SafetyStopCause::SensorStalled: return "sensor-stalled";
    case SafetyStopCause::Reported: return "reported";
    }
    return "reported";
}

SafeRobotArm::SafeRobotArm(RobotArm& arm, ForceSensor& sensor, const SafetyEnvelope& envelope)
    : _arm(arm), _sensor(sensor), _envelope(envelope) {
    _subscription = _sensor.subscribe([this](const SensorSample& s) { onSample(s); });
}

SafeRobotArm::~SafeRobotArm() { _sensor.unsubscribe(_subscription); }

bool SafeRobotArm::needsUser() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _latched.has_value();
}

std::optional<SafetyStopReport> SafeRobotArm::safetyStop() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _latched;
}

void SafeRobotArm::acknowledge() {
    std::lock_guard<std::mutex> lock(_mutex);
    _latched.reset();
    _trip.reset();
}

void SafeRobotArm::reportFault(SafetyStopCause cause, const std::string& what) {
    latch(cause, "safety stop: " + what);
    _arm.stop();
}

void SafeRobotArm::latch(SafetyStopCause cause, const std::string& reason) {
    std::lock_guard<std::mutex> lock(_mutex);
    if (!_latched) _latched = SafetyStopReport{cause, reason}; // the first cause is the one to show
}

void SafeRobotArm::throwIfLatched() const {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_latched) throw SafetyStop(_latched->reason + " (stopped: needs the user to acknowledge before the arm moves again)");
}

// Runs on the sensor's delivery thread (the virtual cell: the motion thread). Only the first trip
// of a motion counts; RobotArm::stop() is thread-safe, so the arm is stopped from here at once
// rather than after the move, which for a move without a force stop (moveToStartPose) or a hold
// would be too late.
void SafeRobotArm::onSample(const SensorSample& s) {
    if (!_inMotion.load()) return;
    const SafetyLimits& l = _envelope.limits();
    const double force_N = norm3(s.wrench, 0);
    const double torque_Nm = norm3(s.wrench, 3);
    bool stopArm = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        std::optional<SafetyStopReport> trip;
        if (_lastSample_s && (s.t_s - *_lastSample_s) * 1000.0 > l.watchdogTimeout_ms)
            trip = SafetyStopReport{SafetyStopCause::SensorStalled,
                                    "safety stop: watchdogTimeout_ms: the sensor stream had a " +
                                        number((s.t_s - *_lastSample_s) * 1000.0, "%.0f") + " ms gap, the limit is " +
                                        number(l.watchdogTimeout_ms, "%.0f") + " ms"};
        _lastSample_s = s.t_s;
        if (force_N >= l.abortForce_N)
            trip = SafetyStopReport{SafetyStopCause::ForceAbort, "safety stop: abortForce_N: |F| reached " + number(force_N) +
                                                                     " N, the limit is " + number(l.abortForce_N) + " N"};
        else if (torque_Nm >= l.abortTorque_Nm)
            trip = SafetyStopReport{SafetyStopCause::TorqueAbort, "safety stop: abortTorque_Nm: |T| reached " +
                                                                      number(torque_Nm, "%.2f") + " N m, the limit is " +
                                                                      number(l.abortTorque_Nm, "%.2f") + " N m"};
        if (trip && !_trip) {
            _trip = std::move(trip);
            stopArm = true;
        }
    }
    if (stopArm) _arm.stop();
}

void SafeRobotArm::backOff(std::string& reason) {
    const SafetyLimits& l = _envelope.limits();
    RelativeMove up;
    up.dz_mm = -l.backOff_mm; // -z: away from the fixture whatever the move was
    MotionSpeed speed;
    speed.speed_mm_s = l.backOffSpeed_mm_s;
    speed.accel_mm_s2 = std::min(l.maxAccel_mm_s2, 100.0);
    StopCondition bounded;
    bounded.maxDuration_s = 2.0 * l.backOff_mm / l.backOffSpeed_mm_s + 1.0;
    try {
        _arm.moveRelative(up, speed, bounded);
        reason += "; backed off " + number(l.backOff_mm) + " mm";
    } catch (const std::exception& e) {
        reason += std::string("; the back-off move failed: ") + e.what();
    }
}

template <class Motion>
MoveReport SafeRobotArm::guarded(const char* what, Motion&& motion) {
    throwIfLatched();
    const double watchdog_ms = _envelope.limits().watchdogTimeout_ms;
    const double age_ms = (_sensor.now_s() - _sensor.lastSample().t_s) * 1000.0;
    if (age_ms > watchdog_ms) {
        const std::string reason = "safety stop: watchdogTimeout_ms: the last sensor sample is " + number(age_ms, "%.0f") +
                                   " ms old, the limit is " + number(watchdog_ms, "%.0f") + " ms (before " + what + ")";
        latch(SafetyStopCause::SensorStalled, reason);
        throw SafetyStop(reason);
    }
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _trip.reset();
        _lastSample_s.reset();
    }
    _stopRequested = false;
    _inMotion = true;
    MoveReport report;
    try {
        report = motion();
    } catch (const std::exception& e) {
        _inMotion = false;
        const std::string reason = std::string("safety stop: the arm failed during ") + what + ": " + e.what();
        latch(SafetyStopCause::ArmFault, reason);
        throw SafetyStop(reason);
    }
    _inMotion = false;
    std::optional<SafetyStopReport> trip;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        trip = std::exchange(_trip, std::nullopt);
    }
    if (trip) {
        std::string reason = trip->reason + " during " + what;
        backOff(reason);
        latch(trip->cause, reason);
        throw SafetyStop(reason);
    }
    if (report.end == MoveEnd::Stopped && !_stopRequested.load()) {
        const std::string reason = std::string("safety stop: the arm stopped by itself during ") + what;
        latch(SafetyStopCause::ArmStopped, reason);
        throw SafetyStop(reason);
    }
    return report;
}

MoveReport SafeRobotArm::moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) {
    throwIfLatched();
    const SafetyVerdict v = _envelope.check({_arm.tcpPose(), _envelope.startPoseTarget(offset), speed});
    if (!v.allowed) throw ArmError(v.reason + " (move to the start pose refused)");
    return guarded("the move to the start pose", [&] { return _arm.moveToStartPose(offset, speed); });
}

MoveReport SafeRobotArm::moveRelative(const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop) {
    throwIfLatched();
    const TaskPose from = _arm.tcpPose();
    const SafetyVerdict v = _envelope.check({from, SafetyEnvelope::relativeTarget(from, delta), speed});
    if (!v.allowed) throw ArmError(v.reason + " (relative move refused)");
    const SafetyLimits& l = _envelope.limits();
    StopCondition bounded = stop;
    bounded.force_N = stricter(stop.force_N, l.abortForce_N);
    bounded.torque_Nm = stricter(stop.torque_Nm, l.abortTorque_Nm);
    return guarded("a relative move", [&] {
        const MoveReport r = _arm.moveRelative(delta, speed, bounded);
        // An arm whose stop condition reads the wrench where this sensor does not (or between its
        // samples) still ends on the envelope's limit: that is an abort too.
        const bool envelopeForce = !(stop.force_N > 0.0 && stop.force_N < l.abortForce_N);
        const bool envelopeTorque = !(stop.torque_Nm > 0.0 && stop.torque_Nm < l.abortTorque_Nm);
        if ((r.end == MoveEnd::ForceLimit && envelopeForce) || (r.end == MoveEnd::TorqueLimit && envelopeTorque)) {
            std::lock_guard<std::mutex> lock(_mutex);
            if (!_trip) {
                const bool force = r.end == MoveEnd::ForceLimit;
                _trip = SafetyStopReport{force ? SafetyStopCause::ForceAbort : SafetyStopCause::TorqueAbort,
                                         force ? "safety stop: abortForce_N: the arm stopped at the limit " + number(l.abortForce_N) + " N"
                                               : "safety stop: abortTorque_Nm: the arm stopped at the limit " +
                                                     number(l.abortTorque_Nm, "%.2f") + " N m"};
            }
        }
        return r;
    });
}

void SafeRobotArm::hold(double seconds) {
    guarded("a hold", [&] {
        _arm.hold(seconds);
        return MoveReport{MoveEnd::Completed, std::max(0.0, seconds)};
    });
}

void SafeRobotArm::stop() {
    _stopRequested = true;
    _arm.stop();
}

TaskPose SafeRobotArm::tcpPose() const { return _arm.tcpPose(); }

std::array<double, 6> SafeRobotArm::jointAngles() const { return _arm.jointAngles(); }

const SafetyEnvelope* safetyEnvelopeOf(const RobotArm& arm) {
    for (const RobotArm* a = &arm; a;) {
        if (const auto* safe = dynamic_cast<const SafeRobotArm*>(a)) return &safe->envelope();
        const auto* decorator = dynamic_cast<const RobotArmDecorator*>(a);
        a = decorator ? &decorator->decorated() : nullptr;
    }
    return nullptr;
}

} // namespace snapid::cell
