// SPDX-License-Identifier: Apache-2.0
#include "cell/SafeRobotArm.h"
#include "method/NumberText.h"

#include "cell/RobotArmDecorator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace snapid::cell {

namespace {

// The watchdog's period: far below any allowed watchdogTimeout_ms (>= 20 ms) and below one CB3
// controller cycle (8 ms), so a stale sensor is seen within 2 ms of the limit.
constexpr auto kWatchdogTick = std::chrono::milliseconds(2);

double norm3(const std::array<double, 6>& w, int first) {
    return std::sqrt(w[first] * w[first] + w[first + 1] * w[first + 1] + w[first + 2] * w[first + 2]);
}

// Safety-stop reports are shown, logged and stored: '.' whatever the locale.
std::string number(double v, const char* format = "%.1f") { return snapid::formatNumbers(format, v); }

// The stricter of the caller's limit (0 = none) and the envelope's.
double stricter(double requested, double envelope) { return requested > 0.0 ? std::min(requested, envelope) : envelope; }

// After these the sensor still reads and the part may be loaded: unload it. After a blind sensor
// or a robot fault the arm does not move again without the user.
bool backsOff(SafetyStopCause c) {
    return c == SafetyStopCause::ForceAbort || c == SafetyStopCause::TorqueAbort || c == SafetyStopCause::SensorSaturated;
}

} // namespace

std::string_view safetyStopCauseKey(SafetyStopCause cause) {
    switch (cause) {
    case SafetyStopCause::ForceAbort: return "force-abort";
    case SafetyStopCause::TorqueAbort: return "torque-abort";
    case SafetyStopCause::ArmFault: return "arm-fault";
    case SafetyStopCause::ArmStopped: return "arm-stopped";
    case SafetyStopCause::SensorStalled: return "sensor-stalled";
    case SafetyStopCause::Reported: return "reported";
    case SafetyStopCause::SensorDropped: return "sensor-dropped";
    case SafetyStopCause::SensorSaturated: return "sensor-saturated";
    case SafetyStopCause::SensorBadFrames: return "sensor-bad-frames";
    case SafetyStopCause::RobotConnectionLost: return "robot-connection-lost";
    case SafetyStopCause::ProtectiveStop: return "protective-stop";
    case SafetyStopCause::EmergencyStop: return "emergency-stop";
    }
    return "reported";
}

SafeRobotArm::SafeRobotArm(RobotArm& arm, ForceSensor& sensor, const SafetyEnvelope& envelope)
    : _arm(arm), _sensor(sensor), _envelope(envelope) {
    _subscription = _sensor.subscribe([this](const protocol::SensorSample& s) { onSample(s); });
}

SafeRobotArm::~SafeRobotArm() {
    {
        std::lock_guard<std::mutex> lock(_watchMutex);
        _quit = true;
    }
    _wake.notify_all();
    if (_watchdog.joinable()) _watchdog.join();
    _sensor.unsubscribe(_subscription);
}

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
}

// The one path every fault takes: latch (the first cause is the one to show), then stop the arm.
void SafeRobotArm::reportFault(SafetyStopCause cause, const std::string& what) {
    latch(cause, "safety stop: " + what);
    _arm.stop();
}

bool SafeRobotArm::latch(SafetyStopCause cause, const std::string& reason) {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_latched) return false;
    _latched = SafetyStopReport{cause, reason};
    return true;
}

std::string SafeRobotArm::latchedReason() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _latched ? _latched->reason : std::string("safety stop");
}

void SafeRobotArm::throwIfLatched() const {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_latched) throw SafetyStop(_latched->reason + " (stopped: needs the user to acknowledge before the arm moves again)");
}

// The newest sample's age against the watchdog; a sensor that never delivered is stale too.
std::optional<std::string> SafeRobotArm::staleSensor(const char* when) const {
    const double limit_ms = _envelope.limits().watchdogTimeout_ms;
    const double age_ms = _sensor.sampleAge_s() * 1000.0;
    if (!(age_ms > limit_ms)) return std::nullopt;
    return "watchdogTimeout_ms: " + _sensor.name() + ": the newest sample is " + number(age_ms) +
           " ms old, the limit is " + number(limit_ms, "%.0f") + " ms (" + when + " " + _motion.load() + ")";
}

void SafeRobotArm::startWatchdog() {
    std::lock_guard<std::mutex> lock(_watchMutex);
    if (!_watchdog.joinable()) _watchdog = std::thread([this] { watchdogLoop(); });
}

// Runs while a motion runs, whether samples arrive or not: a stale sensor latches and stops the
// arm within one tick; a pending stop is repeated each tick, because a wrapped arm that starts its
// move after the stop() call may have cleared it.
void SafeRobotArm::watchdogLoop() {
    std::unique_lock<std::mutex> lock(_watchMutex);
    for (;;) {
        _wake.wait(lock, [&] { return _quit || _inMotion.load(); });
        if (_quit) return;
        lock.unlock();
        if (const auto stale = staleSensor("during")) reportFault(SafetyStopCause::SensorStalled, *stale);
        else if (_stopPending.load()) _arm.stop();
        lock.lock();
        _wake.wait_for(lock, kWatchdogTick, [&] { return _quit; });
    }
}

// Runs on the sensor's delivery thread (the virtual cell: the motion thread). RobotArm::stop() is
// thread-safe, so the arm is stopped from here at once, also in a move without a force stop.
void SafeRobotArm::onSample(const protocol::SensorSample& s) {
    if (!_inMotion.load()) return;
    const SafetyLimits& l = _envelope.limits();
    const double force_N = norm3(s.wrench, 0);
    const double torque_Nm = norm3(s.wrench, 3);
    const std::string during = std::string(" during ") + _motion.load();
    if (s.saturated)
        reportFault(SafetyStopCause::SensorSaturated, _sensor.name() + ": a channel reads its full range (the sensor is overloaded)" + during);
    else if (force_N >= l.abortForce_N)
        reportFault(SafetyStopCause::ForceAbort,
                    "abortForce_N: |F| reached " + number(force_N) + " N, the limit is " + number(l.abortForce_N) + " N" + during);
    else if (torque_Nm >= l.abortTorque_Nm)
        reportFault(SafetyStopCause::TorqueAbort, "abortTorque_Nm: |T| reached " + number(torque_Nm, "%.2f") +
                                                      " N m, the limit is " + number(l.abortTorque_Nm, "%.2f") + " N m" + during);
}

// Straight up, away from the fixture, and only where the envelope allows it: the back-off is a
// motion like any other, never a path around the workspace.
void SafeRobotArm::backOff(std::string& reason) {
    const SafetyLimits& l = _envelope.limits();
    RelativeMove up;
    up.dz_mm = -l.backOff_mm;
    MotionSpeed speed;
    speed.speed_mm_s = l.backOffSpeed_mm_s;
    speed.accel_mm_s2 = std::min(l.maxAccel_mm_s2, 100.0);
    StopCondition bounded;
    bounded.maxDuration_s = 2.0 * l.backOff_mm / l.backOffSpeed_mm_s + 1.0;
    try {
        const TaskPose from = _arm.tcpPose();
        const SafetyVerdict v = _envelope.check({from, SafetyEnvelope::relativeTarget(from, up), speed});
        if (!v.allowed) {
            reason += "; no back-off: " + v.reason;
            return;
        }
        _arm.moveRelative(up, speed, bounded);
        reason += "; backed off " + number(l.backOff_mm) + " mm";
    } catch (const std::exception& e) {
        reason += std::string("; the back-off move failed: ") + e.what();
    }
}

template <class Motion>
MoveReport SafeRobotArm::guarded(const char* what, Motion&& motion) {
    throwIfLatched();
    _motion = what;
    if (const auto stale = staleSensor("before")) {
        latch(SafetyStopCause::SensorStalled, "safety stop: " + *stale);
        throw SafetyStop("safety stop: " + *stale);
    }
    if (_stopPending.exchange(false)) return {MoveEnd::Stopped, 0.0}; // a stop() that came between two moves
    startWatchdog();
    _inMotion = true;
    _wake.notify_all();
    MoveReport report;
    try {
        report = motion();
    } catch (const DeviceFault& e) {
        _inMotion = false;
        latch(e.cause(), std::string("safety stop: ") + e.what() + " (during " + what + ")");
        throw SafetyStop(latchedReason());
    } catch (const std::exception& e) {
        _inMotion = false;
        // A driver that ends the move because its sensor went quiet says so in its own words; the
        // cause is still the sensor's.
        if (const auto stale = staleSensor("during")) latch(SafetyStopCause::SensorStalled, "safety stop: " + *stale);
        latch(SafetyStopCause::ArmFault, std::string("safety stop: the arm failed during ") + what + ": " + e.what());
        throw SafetyStop(latchedReason());
    }
    _inMotion = false;
    return afterMotion(what, report);
}

MoveReport SafeRobotArm::afterMotion(const char* what, const MoveReport& report) {
    if (const auto latched = safetyStop()) { // latched during this motion (throwIfLatched passed)
        std::string reason = latched->reason;
        if (backsOff(latched->cause)) backOff(reason);
        {
            std::lock_guard<std::mutex> lock(_mutex);
            if (_latched) _latched->reason = reason;
        }
        throw SafetyStop(reason);
    }
    if (report.end == MoveEnd::Stopped) {
        if (_stopPending.exchange(false)) return report;
        const std::string reason = std::string("safety stop: the arm stopped by itself during ") + what;
        latch(SafetyStopCause::ArmStopped, reason);
        throw SafetyStop(reason);
    }
    return report;
}

MoveReport SafeRobotArm::moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) {
    throwIfLatched();
    const TaskPose target = _envelope.startPoseTarget(offset);
    // From inside the fixture (a probing that ended a few hundredths of a millimetre off its
    // centre, an arm stopped mid-insertion) the part leaves straight up first, a free move, and
    // moves sideways at the start height: the path, and so the judged speed, never depends on how
    // far off the arm stopped.
    MoveReport retreat{MoveEnd::Completed, 0.0};
    if (const TaskPose from = _arm.tcpPose(); _envelope.movesSidewaysBelowTheStartHeight(from, target)) {
        // 1 mm past the start height: a streamed retreat that stops a little short is out still.
        constexpr double kClearance_mm = 1.0;
        RelativeMove up;
        up.dz_mm = target.position_mm.z() - from.position_mm.z() - kClearance_mm;
        retreat = moveRelative(up, speed);
        if (retreat.end != MoveEnd::Completed) return retreat;
    }
    const SafetyVerdict v = _envelope.check({_arm.tcpPose(), target, speed});
    if (!v.allowed) throw ArmError(v.reason + " (move to the start pose refused)");
    MoveReport report = guarded("the move to the start pose", [&] { return _arm.moveToStartPose(offset, speed); });
    report.duration_s += retreat.duration_s;
    return report;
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
        if (r.end == MoveEnd::ForceLimit && envelopeForce)
            latch(SafetyStopCause::ForceAbort,
                  "safety stop: abortForce_N: the arm stopped at the limit " + number(l.abortForce_N) + " N during a relative move");
        else if (r.end == MoveEnd::TorqueLimit && envelopeTorque)
            latch(SafetyStopCause::TorqueAbort, "safety stop: abortTorque_Nm: the arm stopped at the limit " +
                                                    number(l.abortTorque_Nm, "%.2f") + " N m during a relative move");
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
    _stopPending = true;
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
