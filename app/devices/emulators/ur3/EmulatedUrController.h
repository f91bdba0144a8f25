// SPDX-License-Identifier: Apache-2.0
// The emulated UR controller: robot and safety modes, power and brakes, the register bank, the
// URScript interpreter, and the state snapshot RTDE publishes each controller cycle.
#pragma once

#include "protocol/ur/RtdeProtocol.h"
#include "protocol/ur/UrRobotMode.h"
#include "protocol/ur/UrRuntimeState.h"
#include "protocol/ur/UrSafetyMode.h"
#include "emulators/ur3/Ur3FaultInjection.h"
#include "emulators/ur3/UrRegisterBank.h"
#include "emulators/ur3/UrScriptInterpreter.h"

#include <QObject>
#include <QString>

#include <array>
#include <mutex>
#include <optional>
#include <string>

namespace snapid::emulators {

class EmulatedWorld;

/// What the controller publishes after each cycle (units as RTDE: m, rad, s).
struct UrControllerSnapshot {
    double timestamp_s = 0.0;
    std::array<double, 6> actualQ_rad{};
    std::array<double, 6> actualTcpPose{};  ///< flange in base: x y z (m), rotation vector (rad)
    std::array<double, 6> actualTcpSpeed{}; ///< m/s, rad/s
    snapid::protocol::UrRobotMode robotMode = snapid::protocol::UrRobotMode::PowerOff;
    snapid::protocol::UrSafetyMode safetyMode = snapid::protocol::UrSafetyMode::Normal;
    snapid::protocol::UrRuntimeState runtimeState = snapid::protocol::UrRuntimeState::Stopped;
    std::string programName; ///< the running (or last) program
};

struct EmulatedUrControllerSettings {
    bool poweredOnAtStart = false;    ///< start in RUNNING (power on, brakes released) instead of POWER_OFF
    double powerOnDuration_s = 0.2;   ///< POWER_ON -> IDLE
    double brakeReleaseDuration_s = 0.2; ///< IDLE -> RUNNING
};

/// Lives on the emulator's thread and runs on the world's cycle() signal. snapshot() and the
/// register bank may be read from any thread.
class EmulatedUrController : public QObject {
    Q_OBJECT
public:
    EmulatedUrController(EmulatedWorld& world, const EmulatedUrControllerSettings& settings,
                         const Ur3FaultInjection& faults, QObject* parent = nullptr);

    EmulatedWorld& world() { return _world; }
    UrRegisterBank& registers() { return _registers; }
    UrScriptInterpreter& interpreter() { return _interpreter; }
    UrControllerSnapshot snapshot() const;

    /// Starts a program sent to the secondary interface; "" when started, else why not (one line).
    std::string startProgram(const std::string& text);
    /// Dashboard actions; false when the robot is in no state to do it.
    bool powerOn();
    bool powerOff();
    bool releaseBrakes();
    bool play();
    bool stopProgram();
    bool unlockProtectiveStop();
    /// A protective stop now (fault injection, tests): the program ends, the arm stops.
    void triggerProtectiveStop(const QString& reason);

signals:
    /// A message for RTDE text-message packages (level as RtdeMessageLevel).
    void textMessage(int level, const QString& message, const QString& source);
    /// Emitted after each cycle, once the snapshot is fresh.
    void cycleDone(double t_s);

private:
    void onCycle(double t_s);
    void updateSnapshot(double t_s);
    snapid::protocol::UrRuntimeState runtimeState() const;

    EmulatedWorld& _world;
    EmulatedUrControllerSettings _settings;
    Ur3FaultInjection _faults;
    UrRegisterBank _registers;
    UrScriptInterpreter _interpreter;

    snapid::protocol::UrRobotMode _robotMode = snapid::protocol::UrRobotMode::PowerOff;
    snapid::protocol::UrSafetyMode _safetyMode = snapid::protocol::UrSafetyMode::Normal;
    std::optional<std::pair<snapid::protocol::UrRobotMode, double>> _transition; // mode and when
    std::string _lastProgram;
    std::string _lastProgramText;
    bool _streamingStopFired = false;
    std::optional<double> _firstStreaming_s; ///< the first speedl of this emulator run
    bool _forceStopFired = false;
    bool _emergencyStopFired = false;

    mutable std::mutex _snapshotMutex;
    UrControllerSnapshot _snapshot;
    std::optional<std::array<double, 6>> _previousPose;
    double _previousTime_s = 0.0;
};

} // namespace snapid::emulators
