// SPDX-License-Identifier: Apache-2.0
// Ur3Arm's faults: what ends a motion with a cause (a protective or emergency stop, a stale
// sensor) and what reaches the fault handler between motions (SafeRobotArm::reportFault).
#include "drivers/ur3/Ur3Arm.h"

#include <cmath>

namespace snapid::ur3 {

using namespace snapid::cell;
using namespace snapid::protocol;

namespace {

QString safetyName(std::int32_t safetyMode) {
    if (const auto m = urSafetyModeFromValue(safetyMode)) return QString::fromUtf8(std::string(urSafetyModeName(*m)).c_str());
    return QString::number(safetyMode);
}

QString modeName(std::int32_t robotMode) {
    if (const auto m = urRobotModeFromValue(robotMode)) return QString::fromUtf8(std::string(urRobotModeName(*m)).c_str());
    return QString::number(robotMode);
}

} // namespace

void Ur3Arm::setFaultHandler(FaultHandler handler) {
    std::lock_guard<std::mutex> lock(_handlerMutex);
    _faultHandler = std::move(handler);
}

void Ur3Arm::notifyFault(SafetyStopCause cause, const QString& message) {
    std::lock_guard<std::mutex> lock(_handlerMutex);
    if (_faultHandler) _faultHandler(cause, message.toStdString());
}

// A protective or emergency stop between motions latches as well as one during a motion.
void Ur3Arm::watchSafetyMode(std::int32_t previous, std::int32_t now) {
    if (previous == now) return;
    const auto mode = static_cast<UrSafetyMode>(now);
    if (mode == UrSafetyMode::ProtectiveStop)
        notifyFault(SafetyStopCause::ProtectiveStop, tr("the UR3 at %1 reports a protective stop").arg(_settings.host));
    else if (mode == UrSafetyMode::RobotEmergencyStop || mode == UrSafetyMode::SystemEmergencyStop)
        notifyFault(SafetyStopCause::EmergencyStop, tr("the UR3 at %1 reports an emergency stop").arg(_settings.host));
}

// The sample the force stop may read: none, or one older than sensorTimeout_s, ends the motion
// (the caller's catch sends stopl) rather than reading as zero force.
std::optional<SensorSample> Ur3Arm::freshSample(const char* what) const {
    if (!_sensor) return std::nullopt;
    // The sensor's own newest sample (thread-safe): the same one SafeRobotArm's watchdog judges.
    const SensorSample newest = _sensor->lastSample();
    const std::optional<SensorSample> sample = newest.t_s > 0.0 ? std::optional(newest) : std::nullopt;
    const double age_s = sample ? _sensor->now_s() - sample->t_s : 0.0;
    if (!sample)
        throw DeviceFault(SafetyStopCause::SensorStalled,
                          tr("%1: no sample yet, %2 stopped (stopl)").arg(QString::fromStdString(_sensor->name()), what).toStdString());
    if (age_s > _settings.sensorTimeout_s)
        throw DeviceFault(SafetyStopCause::SensorStalled,
                          tr("watchdogTimeout_ms: %1: the newest sample is %2 ms old when the stop command (stopl) goes out, the limit is %3 ms")
                              .arg(QString::fromStdString(_sensor->name()))
                              .arg(age_s * 1000.0, 0, 'f', 1)
                              .arg(std::lround(_settings.sensorTimeout_s * 1000.0))
                              .toStdString());
    return sample;
}

void Ur3Arm::checkSafety(const Ur3RobotState& s, const char* what) const {
    const auto safety = static_cast<UrSafetyMode>(s.safetyMode);
    if (safety == UrSafetyMode::ProtectiveStop)
        throw DeviceFault(SafetyStopCause::ProtectiveStop,
                          tr("protective stop during %1: find the cause, then unlock it on the pendant (or with an explicit unlock)")
                              .arg(what).toStdString());
    if (safety == UrSafetyMode::RobotEmergencyStop || safety == UrSafetyMode::SystemEmergencyStop)
        throw DeviceFault(SafetyStopCause::EmergencyStop,
                          tr("emergency stop during %1: release the emergency stop button, then power on again").arg(what).toStdString());
    if (safety != UrSafetyMode::Normal && safety != UrSafetyMode::Reduced)
        throw ArmError(tr("the robot is in safety mode %1 during %2").arg(safetyName(s.safetyMode), what).toStdString());
    if (s.robotMode != static_cast<std::int32_t>(UrRobotMode::Running))
        throw ArmError(tr("the robot is not ready for %1: robot mode %2 (power it on and release the brakes)")
                           .arg(what, modeName(s.robotMode)).toStdString());
}

} // namespace snapid::ur3
