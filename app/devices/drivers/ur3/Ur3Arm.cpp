// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/Ur3Arm.h"

#include "cell/SafetyEnvelope.h"
#include "protocol/ur/UrScriptProgram.h"
#include "drivers/ur3/DashboardClient.h"
#include "drivers/ur3/RtdeClient.h"
#include "drivers/ur3/UrScriptSender.h"

#include <QDateTime>
#include <QLoggingCategory>

#include <chrono>
#include <cmath>

Q_LOGGING_CATEGORY(lcUr3Arm, "snapid.ur3.arm")

namespace snapid::ur3 {

using namespace snapid::cell;
using namespace snapid::protocol;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kAtRest_m_s = 1e-4;

Clock::duration seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

} // namespace

Ur3Arm::Ur3Arm(const Ur3ConnectionSettings& settings, const Ur3CellGeometry& geometry, ForceSensor* sensor, QObject* parent)
    : QObject(parent), _settings(settings), _geometry(geometry), _sensor(sensor) {
    if (!(settings.watchdog_s > 0.0)) throw std::invalid_argument("Ur3ConnectionSettings: watchdog_s must be > 0");
    if (settings.rtdeFrequency_Hz > 0.0 && 2.0 / settings.rtdeFrequency_Hz > settings.watchdog_s)
        throw std::invalid_argument("Ur3ConnectionSettings: rtdeFrequency_Hz " + std::to_string(settings.rtdeFrequency_Hz) +
                                    " is too low for watchdog_s " + std::to_string(settings.watchdog_s) +
                                    " (two heartbeats must fit in the watchdog)");
    _programSequence = static_cast<std::int32_t>(QDateTime::currentMSecsSinceEpoch() % 100000) * 1000;

    _io.setObjectName(QStringLiteral("ur3-io"));
    _rtde = new RtdeClient;
    _dashboardClient = new DashboardClient;
    _sender = new UrScriptSender;
    _rtde->moveToThread(&_io);
    _dashboardClient->moveToThread(&_io);
    _sender->moveToThread(&_io);

    // Every handler runs on the I/O thread (context object = the client) and only touches the
    // shared state under _mutex.
    connect(_rtde, &RtdeClient::ready, _rtde, [this] {
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _rtdeReady = true;
            _protocolVersion = _rtde->protocolVersion();
            _frequency_Hz = _rtde->frequency_Hz();
            _controllerMaxFrequency_Hz = _rtde->controllerVersion().maxOutputFrequency_Hz();
            _controllerVersion = QString::fromStdString(_rtde->controllerVersion().text());
        }
        _changed.notify_all();
    });
    connect(_rtde, &RtdeClient::dataReceived, _rtde, [this](const std::vector<RtdeValue>& values) {
        const Ur3RobotState s = decodeUr3RobotState(_rtde->outputRecipe(), values);
        std::int32_t previous = 0;
        {
            std::lock_guard<std::mutex> lock(_mutex);
            previous = _stateSeq > 0 ? _state.safetyMode : s.safetyMode;
            _state = s;
            ++_stateSeq;
        }
        _changed.notify_all();
        watchSafetyMode(previous, s.safetyMode);
    });
    connect(_rtde, &RtdeClient::errorOccurred, _rtde, [this](const QString& m) { setFault(m); });
    connect(_rtde, &RtdeClient::textMessageReceived, _rtde, [this](const QString& m, const QString& source, int) {
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _lastRobotMessage = source.isEmpty() ? m : source + ": " + m;
        }
        emit robotMessage(m);
    });
    connect(_dashboardClient, &DashboardClient::connected, _dashboardClient, [this] {
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _dashboardReady = true;
        }
        _changed.notify_all();
    });
    connect(_dashboardClient, &DashboardClient::errorOccurred, _dashboardClient, [this](const QString& m) { setFault(m); });
    connect(_dashboardClient, &DashboardClient::replyReceived, _dashboardClient,
            [this](int id, DashboardCommand, const QString& line) {
                {
                    std::lock_guard<std::mutex> lock(_mutex);
                    _replies[id] = line;
                }
                _changed.notify_all();
            });
    connect(_sender, &UrScriptSender::connected, _sender, [this] {
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _secondaryReady = true;
        }
        _changed.notify_all();
    });
    connect(_sender, &UrScriptSender::errorOccurred, _sender, [this](const QString& m) { setFault(m); });
    _io.start();

}

Ur3Arm::~Ur3Arm() {
    QMetaObject::invokeMethod(
        _rtde,
        [this] {
            _rtde->disconnectFromRobot(); // on purpose: no "connection closed" error while deleting
            _dashboardClient->disconnectFromRobot();
            _sender->disconnectFromRobot();
            delete _rtde;
            delete _dashboardClient;
            delete _sender;
        },
        Qt::BlockingQueuedConnection);
    _io.quit();
    _io.wait();
}

void Ur3Arm::setFault(const QString& message) {
    bool first = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _lastError = message;
        if (!_fault && (_rtdeReady || _dashboardReady || _secondaryReady || !_fault)) {
            _fault = message;
            first = true;
        }
    }
    _changed.notify_all();
    if (first) {
        qCWarning(lcUr3Arm).noquote() << message;
        notifyFault(SafetyStopCause::RobotConnectionLost, message);
        emit errorOccurred(message);
        emit connectionChanged(false);
    }
}

// ---- connection ---------------------------------------------------------------------------

void Ur3Arm::connectToRobot() {
    disconnectFromRobot();
    UrStreamingProgramSettings ps;
    ps.heartbeatIntRegister = _settings.heartbeatInputRegister;
    ps.commandIntRegister = _settings.commandInputRegister;
    ps.firstDoubleRegister = _settings.firstDoubleInputRegister;
    RtdeClientSettings rs;
    rs.frequency_Hz = _settings.rtdeFrequency_Hz;
    rs.outputs = ur3OutputRecipeNames({_settings.statusOutputRegister, _settings.startedOutputRegister, _settings.endedOutputRegister},
                                      {_settings.commandInputRegister});
    rs.inputs = streamingInputRecipeNames(ps);
    rs.connectTimeout_s = _settings.connectTimeout_s;
    rs.replyTimeout_s = _settings.replyTimeout_s;
    rs.stallTimeout_s = _settings.stateTimeout_s;
    const Ur3ConnectionSettings s = _settings;
    QMetaObject::invokeMethod(_rtde, [this, s, rs] {
        _rtde->connectToRobot(s.host, s.rtdePort, rs);
        _dashboardClient->connectToRobot(s.host, s.dashboardPort, s.connectTimeout_s, s.replyTimeout_s);
        _sender->connectToRobot(s.host, s.secondaryPort, s.connectTimeout_s);
    });
    {
        std::unique_lock<std::mutex> lock(_mutex);
        const auto deadline = Clock::now() + seconds(_settings.connectTimeout_s + 4.0 * _settings.replyTimeout_s);
        const bool done = _changed.wait_until(lock, deadline, [&] {
            return _fault || (_rtdeReady && _dashboardReady && _secondaryReady && _stateSeq > 0);
        });
        if (!_fault && !done)
            _fault = tr("connecting to the robot at %1 timed out (RTDE %2, dashboard %3, URScript %4)")
                         .arg(_settings.host, _rtdeReady ? "ok" : "no answer", _dashboardReady ? "ok" : "no answer",
                              _secondaryReady ? "ok" : "no answer");
        if (_fault) {
            const QString reason = *_fault;
            lock.unlock();
            disconnectFromRobot();
            throw ArmError(reason.toStdString());
        }
    }
    try {
        const QString model = dashboard(DashboardCommand::GetRobotModel);
        std::lock_guard<std::mutex> lock(_mutex);
        _robotModel = QString::fromStdString(parseRobotModelReply(model.toStdString()));
    } catch (const DashboardReplyError&) {
        // Controllers before 3.12 / 5.6 do not know "get robot model": leave it empty.
    }
    try {
        const QString version = dashboard(DashboardCommand::PolyscopeVersion);
        std::lock_guard<std::mutex> lock(_mutex);
        _softwareVersion = QString::fromStdString(parsePolyscopeVersionReply(version.toStdString()));
    } catch (const DashboardReplyError&) {
    }
    qCInfo(lcUr3Arm).noquote() << "connected to" << _settings.host << "model" << _robotModel << "software" << _softwareVersion
                               << "RTDE v" + QString::number(_protocolVersion) << _frequency_Hz << "Hz";
    emit connectionChanged(true);
}

void Ur3Arm::disconnectFromRobot() {
    QMetaObject::invokeMethod(
        _rtde,
        [this] {
            _rtde->disconnectFromRobot();
            _dashboardClient->disconnectFromRobot();
            _sender->disconnectFromRobot();
        },
        Qt::BlockingQueuedConnection);
    bool was = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        was = _rtdeReady && !_fault;
        _rtdeReady = _dashboardReady = _secondaryReady = false;
        _fault.reset();
        _stateSeq = 0;
        _state = Ur3RobotState{};
        _replies.clear();
        _stream = StreamCommand{};
    }
    _changed.notify_all();
    if (was) emit connectionChanged(false);
}

bool Ur3Arm::isConnected() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _rtdeReady && _dashboardReady && _secondaryReady && !_fault;
}

Ur3Status Ur3Arm::status() const {
    std::lock_guard<std::mutex> lock(_mutex);
    Ur3Status s;
    s.connected = _rtdeReady && _dashboardReady && _secondaryReady && !_fault;
    s.robotModel = _robotModel;
    s.softwareVersion = _softwareVersion;
    s.controllerVersion = _controllerVersion;
    s.rtdeProtocolVersion = _protocolVersion;
    s.rtdeFrequency_Hz = _frequency_Hz;
    s.robotMode = urRobotModeFromValue(_state.robotMode).value_or(UrRobotMode::Disconnected);
    s.safetyMode = _state.safetyMode;
    s.runtimeState = urRuntimeStateFromValue(_state.runtimeState).value_or(UrRuntimeState::Stopped);
    s.lastError = _lastError;
    s.lastRobotMessage = _lastRobotMessage;
    return s;
}

Ur3RobotState Ur3Arm::robotState() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _state;
}

QString Ur3Arm::dashboard(DashboardCommand command) {
    requireConnected("a dashboard command");
    int id = 0;
    QMetaObject::invokeMethod(_dashboardClient, [&] { id = _dashboardClient->send(command); }, Qt::BlockingQueuedConnection);
    const QString text = QString::fromUtf8(std::string(dashboardCommandText(command)).c_str());
    if (id == 0) throw ArmError(tr("dashboard '%1': the dashboard is not connected").arg(text).toStdString());
    std::unique_lock<std::mutex> lock(_mutex);
    const bool answered = _changed.wait_for(lock, seconds(_settings.replyTimeout_s + 0.5),
                                            [&] { return _replies.count(id) > 0 || _fault.has_value(); });
    if (_replies.count(id)) {
        const QString line = _replies[id];
        _replies.erase(id);
        return line;
    }
    if (_fault) throw ArmError(tr("dashboard '%1': %2").arg(text, *_fault).toStdString());
    (void)answered;
    throw ArmError(tr("dashboard '%1': no reply within %2 s").arg(text).arg(_settings.replyTimeout_s).toStdString());
}

void Ur3Arm::powerOnAndReleaseBrakes(double timeout_s) {
    requireConnected("power on");
    if (robotState().robotMode == static_cast<std::int32_t>(UrRobotMode::Running)) return;
    auto act = [&](DashboardCommand c) {
        const DashboardActionReply r = parseDashboardActionReply(c, dashboard(c).toStdString());
        if (!r.succeeded)
            throw ArmError(tr("the robot refused '%1': %2 (on e-Series, is it in remote control mode?)")
                               .arg(QString::fromUtf8(std::string(dashboardCommandText(c)).c_str()), QString::fromStdString(r.replyLine))
                               .toStdString());
    };
    const auto mode = [](const Ur3RobotState& s) { return s.robotMode; };
    if (robotState().robotMode != static_cast<std::int32_t>(UrRobotMode::Idle)) {
        act(DashboardCommand::PowerOn);
        waitForState([&](const Ur3RobotState& s) { return mode(s) == static_cast<std::int32_t>(UrRobotMode::Idle) ||
                                                          mode(s) == static_cast<std::int32_t>(UrRobotMode::Running); },
                     timeout_s, "power on", "robot mode IDLE");
    }
    act(DashboardCommand::BrakeRelease);
    waitForState([&](const Ur3RobotState& s) { return mode(s) == static_cast<std::int32_t>(UrRobotMode::Running); }, timeout_s,
                 "brake release", "robot mode RUNNING");
}

void Ur3Arm::unlockProtectiveStop() {
    requireConnected("unlocking the protective stop");
    const DashboardActionReply r =
        parseDashboardActionReply(DashboardCommand::UnlockProtectiveStop, dashboard(DashboardCommand::UnlockProtectiveStop).toStdString());
    if (!r.succeeded) throw ArmError(tr("the robot refused to unlock the protective stop: %1").arg(QString::fromStdString(r.replyLine)).toStdString());
    dashboard(DashboardCommand::CloseSafetyPopup);
    waitForState([](const Ur3RobotState& s) {
        return s.safetyMode == static_cast<std::int32_t>(UrSafetyMode::Normal) ||
               s.safetyMode == static_cast<std::int32_t>(UrSafetyMode::Reduced);
    }, 5.0, "unlocking the protective stop", "safety mode NORMAL");
}

// ---- state --------------------------------------------------------------------------------

void Ur3Arm::requireConnected(const char* what) const {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_fault) throw ArmError(tr("cannot start %1: %2 (reconnect first)").arg(what, *_fault).toStdString());
    if (!(_rtdeReady && _dashboardReady && _secondaryReady))
        throw ArmError(tr("cannot start %1: the robot is not connected").arg(what).toStdString());
}

void Ur3Arm::requireReady(const char* what) const {
    requireConnected(what);
    checkSafety(robotState(), what);
}

std::uint64_t Ur3Arm::currentSeq() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return _stateSeq;
}

Ur3RobotState Ur3Arm::nextState(std::uint64_t& seq, const char* what) {
    QString fault;
    {
        std::unique_lock<std::mutex> lock(_mutex);
        const bool fresh = _changed.wait_for(lock, seconds(_settings.stateTimeout_s), [&] { return _stateSeq > seq || _fault.has_value(); });
        if (_fault) {
            fault = *_fault;
        } else if (fresh) {
            seq = _stateSeq;
            return _state;
        }
    }
    if (fault.isEmpty()) {
        setFault(tr("RTDE stream stalled: no robot state for %1 ms").arg(std::lround(_settings.stateTimeout_s * 1000.0)));
        std::lock_guard<std::mutex> lock(_mutex);
        fault = _fault.value_or(QString());
    }
    throw DeviceFault(SafetyStopCause::RobotConnectionLost,
                      tr("%1 ended: %2; the robot's watchdog stops the arm").arg(what, fault).toStdString());
}

template <class Predicate>
Ur3RobotState Ur3Arm::waitForState(Predicate&& done, double timeout_s, const char* what, const char* waitingFor) {
    std::uint64_t seq = currentSeq();
    const auto deadline = Clock::now() + seconds(timeout_s);
    for (;;) {
        const Ur3RobotState s = nextState(seq, what);
        if (done(s)) return s;
        if (Clock::now() > deadline)
            throw ArmError(tr("%1: the robot did not reach %2 within %3 s").arg(what, waitingFor).arg(timeout_s).toStdString());
    }
}

TaskPose Ur3Arm::tcpPose() const {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_stateSeq == 0) throw ArmError("the UR3 pose is unknown: not connected");
    return _geometry.taskPose(_state.actualTcpPose);
}

std::array<double, 6> Ur3Arm::jointAngles() const {
    std::lock_guard<std::mutex> lock(_mutex);
    if (_stateSeq == 0) throw ArmError("the UR3 joint angles are unknown: not connected");
    return _state.actualQ_rad;
}

QString Ur3Arm::robotMessageSuffix() const {
    const QString message = status().lastRobotMessage;
    return message.isEmpty() ? QString() : ": " + message;
}

double Ur3Arm::controllerCycle_s() const {
    std::lock_guard<std::mutex> lock(_mutex);
    return 1.0 / _controllerMaxFrequency_Hz;
}

// ---- programs -----------------------------------------------------------------------------

std::int32_t Ur3Arm::nextProgramSequence() { return ++_programSequence; }

std::string Ur3Arm::withSequenceMarkers(const std::string& program, std::int32_t sequence) const {
    // The program announces its own sequence number at its start and end, so the driver never
    // mistakes a register value left by an earlier program for this one's.
    const std::size_t firstLineEnd = program.find('\n');
    const std::size_t lastEnd = program.rfind("end");
    const std::string n = std::to_string(sequence);
    return program.substr(0, firstLineEnd + 1) + "  write_output_integer_register(" + std::to_string(_settings.startedOutputRegister) +
           ", " + n + ")\n" + program.substr(firstLineEnd + 1, lastEnd - firstLineEnd - 1) + "  write_output_integer_register(" +
           std::to_string(_settings.endedOutputRegister) + ", " + n + ")\n" + program.substr(lastEnd);
}

void Ur3Arm::sendProgram(const std::string& text) {
    bool sent = false;
    const QString program = QString::fromStdString(text);
    QMetaObject::invokeMethod(_sender, [&] { sent = _sender->sendProgram(program); }, Qt::BlockingQueuedConnection);
    if (!sent) throw ArmError("cannot send the motion program: the URScript connection is closed");
}

void Ur3Arm::sendStopProgram() {
    // Replaces whatever runs by a program that only decelerates the arm.
    const std::string text = "def snapid_stop():\n  stopl(" + urScriptNumber(_settings.stopDeceleration_m_s2) + ")\nend\n";
    const QString program = QString::fromStdString(text);
    QMetaObject::invokeMethod(_sender, [this, program] { _sender->sendProgram(program); }, Qt::QueuedConnection);
}

void Ur3Arm::pushInputs() {
    QMetaObject::invokeMethod(_rtde, [this] {
        StreamCommand c;
        {
            std::lock_guard<std::mutex> lock(_mutex);
            c = _stream;
        }
        std::vector<RtdeValue> values{c.heartbeat, c.command};
        for (double v : c.twist) values.emplace_back(v);
        _rtde->sendInputs(values);
    }, Qt::QueuedConnection);
}

// ---- motions ------------------------------------------------------------------------------

MoveReport Ur3Arm::moveToStartPose(const PoseOffset& offset, const MotionSpeed& speed) {
    const char* what = "the move to the start pose";
    requireReady(what);
    if (!(speed.speed_mm_s > 0.0) || !(speed.accel_mm_s2 > 0.0)) throw ArmError("move to the start pose: speed and acceleration must be > 0");
    _stopRequested = false;
    const TaskPose target = SafetyEnvelope(SafetyLimits{}, _geometry.nominalStart()).startPoseTarget(offset);
    const TaskPose from = tcpPose();
    UrLinearMotion motion;
    motion.speed_m_s = speed.speed_mm_s / 1000.0;
    motion.acceleration_m_s2 = speed.accel_mm_s2 / 1000.0;
    const std::int32_t sequence = nextProgramSequence();
    const std::string program = withSequenceMarkers(
        makeLinearMoveProgram("snapid_move", "SnapID: linear move to the start pose", {_geometry.controllerPose(target)}, motion), sequence);
    std::uint64_t seq = currentSeq();
    sendProgram(program);

    const double distance_mm = (target.position_mm - from.position_mm).norm();
    const auto startDeadline = Clock::now() + seconds(_settings.programStartTimeout_s);
    const auto endDeadline = Clock::now() + seconds(_settings.programStartTimeout_s + 3.0 * distance_mm / speed.speed_mm_s + 10.0);
    std::optional<double> started_s;
    try {
        for (;;) {
            const Ur3RobotState s = nextState(seq, what);
            checkSafety(s, what);
            freshSample(what);
            const auto reg = [&](int r) { return s.outputInt[static_cast<std::size_t>(r)]; };
            if (!started_s && reg(_settings.startedOutputRegister) == sequence) started_s = s.timestamp_s;
            if (_stopRequested) {
                sendStopProgram();
                const Ur3RobotState rest = waitForState([](const Ur3RobotState& x) { return x.linearSpeed_m_s() < kAtRest_m_s; }, 5.0, what, "rest");
                return {MoveEnd::Stopped, started_s ? rest.timestamp_s - *started_s : 0.0};
            }
            if (started_s && reg(_settings.endedOutputRegister) == sequence && s.linearSpeed_m_s() < kAtRest_m_s)
                return {MoveEnd::Completed, s.timestamp_s - *started_s};
            if (!started_s && Clock::now() > startDeadline)
                throw ArmError(tr("the robot did not start the move program within %1 s%2")
                                   .arg(_settings.programStartTimeout_s)
                                   .arg(robotMessageSuffix())
                                   .toStdString());
            if (Clock::now() > endDeadline) throw ArmError("the move to the start pose did not end in time");
        }
    } catch (const ArmError&) {
        if (isConnected()) sendStopProgram();
        throw;
    }
}

void Ur3Arm::hold(double seconds_) {
    requireConnected("a hold");
    std::unique_lock<std::mutex> lock(_mutex);
    _changed.wait_for(lock, seconds(std::max(0.0, seconds_)), [&] { return _fault.has_value() || _stopRequested.load(); });
    if (_fault) throw ArmError(tr("hold ended: %1").arg(*_fault).toStdString());
}

void Ur3Arm::stop() {
    _stopRequested = true;
    // A streamed move gets its "finish" (the program's stopl) now, from this thread, rather than
    // at the motion loop's next RTDE cycle: a stop from a fault detector saves up to one cycle.
    bool streaming = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        if (_stream.active) {
            streaming = true;
            ++_stream.heartbeat;
            _stream.command = kUrStreamingCommandFinish;
            _stream.twist = {};
        }
    }
    if (streaming) pushInputs();
    _changed.notify_all();
}

} // namespace snapid::ur3
