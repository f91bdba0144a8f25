// SPDX-License-Identifier: Apache-2.0
// Why the safe arm latched, and the device error that carries it: every fault a driver detects
// (sensor stall, drop, saturation, bad frames; robot connection, protective stop, e-stop) reaches
// SafeRobotArm as one of these causes, thrown during a motion or reported from outside.
#pragma once

#include "cell/RobotArm.h"

#include <functional>
#include <string>
#include <string_view>

namespace snapid::cell {

enum class SafetyStopCause {
    ForceAbort,          ///< |F| reached SafetyLimits::abortForce_N during a motion
    TorqueAbort,         ///< |T| reached SafetyLimits::abortTorque_Nm during a motion
    ArmFault,            ///< the wrapped arm failed during a motion (another error)
    ArmStopped,          ///< the wrapped arm stopped by itself (not asked to by stop())
    SensorStalled,       ///< the newest sensor sample was older than SafetyLimits::watchdogTimeout_ms
    Reported,            ///< reportFault() from the user interface (an emergency stop button)
    SensorDropped,       ///< the sensor's connection (socket, serial port) was lost
    SensorSaturated,     ///< a sensor channel read its full range during a motion
    SensorBadFrames,     ///< too many frames with a bad CRC or garbage in one second
    RobotConnectionLost, ///< RTDE, dashboard or URScript connection lost or stalled
    ProtectiveStop,      ///< the controller's protective stop
    EmergencyStop,       ///< the controller's emergency stop
};

/// "force-abort", "torque-abort", "arm-fault", "arm-stopped", "sensor-stalled", "reported",
/// "sensor-dropped", "sensor-saturated", "sensor-bad-frames", "robot-connection-lost",
/// "protective-stop", "emergency-stop".
std::string_view safetyStopCauseKey(SafetyStopCause cause);

/// An ArmError a driver throws when it knows the cause: SafeRobotArm latches with that cause.
class DeviceFault : public ArmError {
public:
    DeviceFault(SafetyStopCause cause, const std::string& what) : ArmError(what), _cause(cause) {}
    SafetyStopCause cause() const { return _cause; }

private:
    SafetyStopCause _cause;
};

/// A fault a driver's own thread detects (between or during motions): SafeRobotArm::reportFault.
using FaultHandler = std::function<void(SafetyStopCause, const std::string&)>;

} // namespace snapid::cell
