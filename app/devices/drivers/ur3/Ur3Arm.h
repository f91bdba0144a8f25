// SPDX-License-Identifier: Apache-2.0
// The real UR3 behind the RobotArm interface: RTDE for state, URScript on the secondary interface
// for motion (movel programs, and a watchdog-guarded streaming program for insertion and probing),
// the dashboard for power, brakes and protective stops.
#pragma once

#include "protocol/ur/DashboardProtocol.h"
#include "protocol/ur/UrScriptProgram.h"
#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/SafetyStopCause.h"
#include "drivers/ur3/Ur3CellGeometry.h"
#include "drivers/ur3/Ur3ConnectionSettings.h"
#include "drivers/ur3/Ur3RobotState.h"

#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>

namespace snapid::ur3 {

class RtdeClient;
class DashboardClient;
class UrScriptSender;

/// What a status line or `snapid devices` shows.
struct Ur3Status {
    bool connected = false;
    QString robotModel;        ///< "UR3" (dashboard get robot model; empty on old controllers)
    QString softwareVersion;   ///< "3.15.7.106331" (dashboard PolyscopeVersion)
    QString controllerVersion; ///< RTDE controller version
    int rtdeProtocolVersion = 0;
    double rtdeFrequency_Hz = 0.0;
    snapid::protocol::UrRobotMode robotMode = snapid::protocol::UrRobotMode::Disconnected;
    std::int32_t safetyMode = 0; ///< UrSafetyMode value (newer controllers have more than are named)
    snapid::protocol::UrRuntimeState runtimeState = snapid::protocol::UrRuntimeState::Stopped;
    QString lastError;
    QString lastRobotMessage;
};

/// Construct with the settings, the cell geometry and the sensor the StopCondition reads (may be
/// nullptr: a move with a force or torque stop is then refused), then connectToRobot(). The sockets live on
/// the arm's own I/O thread; the blocking calls (motions, hold, connect, dashboard) run on the
/// caller's thread (one worker, never the I/O thread) and wait on a condition variable. stop() may
/// be called from any thread. A lost connection, a stalled RTDE stream, a protective or emergency
/// stop or the robot's watchdog end the move with ArmError; the arm is then stopped (the streaming
/// program's watchdog stops it even when no connection is left). Nothing here ever unlocks a
/// protective stop on its own.
class Ur3Arm final : public QObject, public snapid::cell::RobotArm {
    Q_OBJECT
public:
    Ur3Arm(const Ur3ConnectionSettings& settings, const Ur3CellGeometry& geometry,
           snapid::cell::ForceSensor* sensor, QObject* parent = nullptr);
    ~Ur3Arm() override;
    Ur3Arm(const Ur3Arm&) = delete;
    Ur3Arm& operator=(const Ur3Arm&) = delete;

    /// Connects RTDE (handshake, recipes, streaming), the dashboard and the secondary interface,
    /// reads the robot model and software version. Reconnects when called again (after a fault).
    /// Throws ArmError with one line naming what failed.
    void connectToRobot();
    void disconnectFromRobot();
    bool isConnected() const;
    Ur3Status status() const;
    Ur3RobotState robotState() const;
    const Ur3ConnectionSettings& settings() const { return _settings; }
    const Ur3CellGeometry& geometry() const { return _geometry; }

    /// An explicit user action: power on, wait for IDLE, release the brakes, wait for RUNNING.
    void powerOnAndReleaseBrakes(double timeout_s = 30.0);
    /// An explicit user action only: releases a protective stop (after the cause was inspected)
    /// and closes the safety popup. Nothing in SnapID calls this automatically.
    void unlockProtectiveStop();
    /// Sends one dashboard command and returns its reply line. Throws ArmError on no reply.
    QString dashboard(snapid::protocol::DashboardCommand command);
    /// Called on the I/O thread for a fault seen between motions too: a lost or stalled connection,
    /// a protective or emergency stop in the robot's state stream (SafeRobotArm::reportFault).
    void setFaultHandler(snapid::cell::FaultHandler handler);

    // RobotArm
    snapid::cell::MoveReport moveToStartPose(const snapid::cell::PoseOffset& offset,
                                             const snapid::cell::MotionSpeed& speed) override;
    snapid::cell::MoveReport moveRelative(const snapid::cell::RelativeMove& delta, const snapid::cell::MotionSpeed& speed,
                                          const snapid::cell::StopCondition& stop = {}) override;
    void hold(double seconds) override;
    void stop() override;
    snapid::cell::TaskPose tcpPose() const override;
    std::array<double, 6> jointAngles() const override;

signals:
    void connectionChanged(bool connected);
    /// One line a user understands (connection, stall, protective stop, refused program).
    void errorOccurred(const QString& message);
    /// A text message from the controller (RTDE 'M').
    void robotMessage(const QString& message);

private:
    struct StreamCommand {
        bool active = false;
        std::int32_t heartbeat = 0;
        std::int32_t command = 0;
        std::array<double, 6> twist{};
    };

    void setFault(const QString& message);
    void requireConnected(const char* what) const;
    void requireReady(const char* what) const;
    void checkSafety(const Ur3RobotState& s, const char* what) const;
    Ur3RobotState nextState(std::uint64_t& seq, const char* what);
    std::uint64_t currentSeq() const;
    template <class Predicate>
    Ur3RobotState waitForState(Predicate&& done, double timeout_s, const char* what, const char* waitingFor);
    void sendProgram(const std::string& text);
    void sendStopProgram();
    void pushInputs();
    std::int32_t nextProgramSequence();
    std::string withSequenceMarkers(const std::string& program, std::int32_t sequence) const;
    double controllerCycle_s() const;
    QString robotMessageSuffix() const; ///< ": <the robot's last message>", or empty
    // The streamed move (Ur3ArmStreaming.cpp).
    snapid::protocol::UrStreamingProgramSettings streamingProgramSettings(const snapid::cell::MotionSpeed& speed) const;
    void beat(std::int32_t command, const std::array<double, 6>& twist);
    void armStream(std::uint64_t& seq, const char* what);
    std::optional<snapid::protocol::SensorSample> freshSample(const char* what) const;
    void notifyFault(snapid::cell::SafetyStopCause cause, const QString& message);
    void watchSafetyMode(std::int32_t previous, std::int32_t now);

    Ur3ConnectionSettings _settings;
    Ur3CellGeometry _geometry;
    snapid::cell::ForceSensor* _sensor;

    QThread _io;
    RtdeClient* _rtde = nullptr;
    DashboardClient* _dashboardClient = nullptr;
    UrScriptSender* _sender = nullptr;

    mutable std::mutex _mutex;
    std::condition_variable _changed;
    bool _rtdeReady = false, _dashboardReady = false, _secondaryReady = false;
    std::optional<QString> _fault;
    QString _lastError, _lastRobotMessage;
    Ur3RobotState _state;
    std::uint64_t _stateSeq = 0;
    std::map<int, QString> _replies;
    StreamCommand _stream;
    QString _robotModel, _softwareVersion, _controllerVersion;
    int _protocolVersion = 0;
    double _frequency_Hz = 0.0;
    double _controllerMaxFrequency_Hz = 125.0;
    std::atomic<bool> _stopRequested{false};
    std::int32_t _programSequence = 0;

    mutable std::mutex _handlerMutex;
    snapid::cell::FaultHandler _faultHandler;
};

} // namespace snapid::ur3
