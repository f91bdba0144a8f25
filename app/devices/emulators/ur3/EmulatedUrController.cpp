// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/EmulatedUrController.h"

#include "emulators/FaultClock.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QLoggingCategory>

#include <cmath>

Q_LOGGING_CATEGORY(lcUrController, "snapid.emulator.ur3.controller")

namespace snapid::emulators {

using snapid::protocol::RtdeMessageLevel;
using snapid::protocol::UrRobotMode;
using snapid::protocol::UrRuntimeState;
using snapid::protocol::UrSafetyMode;
using snapid::cell::VirtualCellWorld;

namespace {
std::array<double, 6> poseVector(const Eigen::Isometry3d& t) {
    const Eigen::AngleAxisd aa(t.linear());
    const Eigen::Vector3d r = aa.axis() * aa.angle();
    return {t.translation().x(), t.translation().y(), t.translation().z(), r.x(), r.y(), r.z()};
}
Eigen::Isometry3d poseFromVector(const std::array<double, 6>& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    const Eigen::Vector3d r(p[3], p[4], p[5]);
    if (r.norm() > 1e-12) t.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
    return t;
}
} // namespace

EmulatedUrController::EmulatedUrController(EmulatedWorld& world, const EmulatedUrControllerSettings& settings,
                                           const Ur3FaultInjection& faults, QObject* parent)
    : QObject(parent), _world(world), _settings(settings), _faults(faults), _interpreter(world, _registers, this) {
    if (settings.poweredOnAtStart) _robotMode = UrRobotMode::Running;
    connect(&world, &EmulatedWorld::cycle, this, &EmulatedUrController::onCycle);
    connect(&_interpreter, &UrScriptInterpreter::runtimeError, this, [this](const QString& m) {
        qCWarning(lcUrController).noquote() << m;
        emit textMessage(static_cast<int>(RtdeMessageLevel::Error), m, QStringLiteral("URScript"));
    });
    connect(&_interpreter, &UrScriptInterpreter::programStarted, this, [this](const QString& name) {
        _lastProgram = name.toStdString();
        qCInfo(lcUrController).noquote() << "program started:" << name;
    });
    connect(&_interpreter, &UrScriptInterpreter::programEnded, this, [](const QString& name, const QString& reason) {
        qCInfo(lcUrController).noquote() << "program ended:" << name << (reason.isEmpty() ? QString() : "(" + reason + ")");
    });
    updateSnapshot(world.time_s());
}

UrControllerSnapshot EmulatedUrController::snapshot() const {
    std::lock_guard<std::mutex> lock(_snapshotMutex);
    return _snapshot;
}

UrRuntimeState EmulatedUrController::runtimeState() const {
    if (_safetyMode != UrSafetyMode::Normal && _safetyMode != UrSafetyMode::Reduced) return UrRuntimeState::Paused;
    return _interpreter.isRunning() ? UrRuntimeState::Playing : UrRuntimeState::Stopped;
}

std::string EmulatedUrController::startProgram(const std::string& text) {
    std::string refusal;
    if (_robotMode != UrRobotMode::Running)
        refusal = "the robot is not ready (robot mode " + std::string(snapid::protocol::urRobotModeName(_robotMode)) +
                  "): power it on and release the brakes";
    else if (_safetyMode != UrSafetyMode::Normal && _safetyMode != UrSafetyMode::Reduced)
        refusal = "the robot is in " + std::string(snapid::protocol::urSafetyModeName(_safetyMode)) +
                  ": unlock it from the dashboard or the pendant first";
    else
        refusal = _interpreter.start(text);
    if (refusal.empty()) {
        _lastProgramText = text;
    } else {
        const QString m = QStringLiteral("program refused: %1").arg(QString::fromStdString(refusal));
        qCWarning(lcUrController).noquote() << m << monotonicStamp(); // a host's stop after a safety stop
        emit textMessage(static_cast<int>(RtdeMessageLevel::Error), m, QStringLiteral("Controller"));
    }
    return refusal;
}

bool EmulatedUrController::powerOn() {
    if (_robotMode != UrRobotMode::PowerOff) return _robotMode == UrRobotMode::Idle || _robotMode == UrRobotMode::Running ||
                                                     _robotMode == UrRobotMode::PowerOn;
    _robotMode = UrRobotMode::PowerOn;
    _transition = {UrRobotMode::Idle, _world.time_s() + _settings.powerOnDuration_s};
    return true;
}

bool EmulatedUrController::powerOff() {
    _interpreter.abort(QStringLiteral("power off"));
    _robotMode = UrRobotMode::PowerOff;
    _transition.reset();
    return true;
}

bool EmulatedUrController::releaseBrakes() {
    if (_robotMode == UrRobotMode::Running) return true;
    if (_robotMode != UrRobotMode::Idle) return false;
    _transition = {UrRobotMode::Running, _world.time_s() + _settings.brakeReleaseDuration_s};
    return true;
}

bool EmulatedUrController::play() {
    if (_lastProgramText.empty() || _interpreter.isRunning()) return _interpreter.isRunning();
    return startProgram(_lastProgramText).empty();
}

bool EmulatedUrController::stopProgram() {
    _interpreter.abort(QStringLiteral("stopped from the dashboard"));
    return true;
}

bool EmulatedUrController::unlockProtectiveStop() {
    if (_safetyMode == UrSafetyMode::ProtectiveStop) {
        _safetyMode = UrSafetyMode::Normal;
        qCInfo(lcUrController) << "protective stop released";
    }
    return _safetyMode == UrSafetyMode::Normal;
}

void EmulatedUrController::triggerProtectiveStop(const QString& reason) {
    _interpreter.abort(QStringLiteral("protective stop"));
    _safetyMode = UrSafetyMode::ProtectiveStop;
    const QString m = QStringLiteral("Protective stop: %1").arg(reason);
    qCWarning(lcUrController).noquote() << m;
    emit textMessage(static_cast<int>(RtdeMessageLevel::Error), m, QStringLiteral("Safety"));
}

void EmulatedUrController::onCycle(double t_s) {
    if (_transition && t_s >= _transition->second) {
        _robotMode = _transition->first;
        _transition.reset();
    }
    if (_interpreter.isRunning()) {
        // The stops fire during a streamed motion, the given time after the first one started.
        if (_interpreter.streamingSince_s() && !_firstStreaming_s) _firstStreaming_s = *_interpreter.streamingSince_s();
        const double streamed_s = _interpreter.streamingSince_s() ? t_s - *_firstStreaming_s : -1.0;
        if (_faults.protectiveStopAfterStreaming_s > 0.0 && !_streamingStopFired &&
            streamed_s >= _faults.protectiveStopAfterStreaming_s) {
            _streamingStopFired = true;
            qCWarning(lcUrController).noquote() << "injected fault: protective stop" << monotonicStamp();
            triggerProtectiveStop(QStringLiteral("injected fault, %1 s into the streamed motion")
                                      .arg(_faults.protectiveStopAfterStreaming_s));
        }
        if (_faults.emergencyStopAfterStreaming_s > 0.0 && !_emergencyStopFired &&
            streamed_s >= _faults.emergencyStopAfterStreaming_s) {
            _emergencyStopFired = true;
            qCWarning(lcUrController).noquote() << "injected fault: emergency stop" << monotonicStamp();
            _interpreter.abort(QStringLiteral("emergency stop"));
            _safetyMode = UrSafetyMode::RobotEmergencyStop;
            const QString m = QStringLiteral("Emergency stop: injected fault, %1 s into the streamed motion")
                                  .arg(_faults.emergencyStopAfterStreaming_s);
            qCWarning(lcUrController).noquote() << m;
            emit textMessage(static_cast<int>(RtdeMessageLevel::Error), m, QStringLiteral("Safety"));
        }
        const double fz = std::abs(_world.inspect([](const VirtualCellWorld& w) { return w.trueWrench()[2]; }));
        if (_faults.protectiveStopAboveFz_N > 0.0 && !_forceStopFired && fz > _faults.protectiveStopAboveFz_N) {
            _forceStopFired = true;
            triggerProtectiveStop(QStringLiteral("injected fault, |Fz| %1 N above %2 N").arg(fz, 0, 'f', 1)
                                      .arg(_faults.protectiveStopAboveFz_N));
        }
    }
    _interpreter.cycle(t_s);
    updateSnapshot(t_s);
    emit cycleDone(t_s);
}

void EmulatedUrController::updateSnapshot(double t_s) {
    const Eigen::Isometry3d flange = _interpreter.flangeInBase();
    const auto q = _world.inspect([](const VirtualCellWorld& w) { return w.jointAngles(); });
    UrControllerSnapshot s;
    s.timestamp_s = t_s;
    std::copy(q.begin(), q.end(), s.actualQ_rad.begin());
    s.actualTcpPose = poseVector(flange);
    if (_previousPose && t_s > _previousTime_s) {
        const double dt = t_s - _previousTime_s;
        const Eigen::Isometry3d before = poseFromVector(*_previousPose);
        const Eigen::Vector3d v = (flange.translation() - before.translation()) / dt;
        const Eigen::AngleAxisd turn(flange.linear() * before.linear().transpose());
        const Eigen::Vector3d w = turn.axis() * turn.angle() / dt;
        s.actualTcpSpeed = {v.x(), v.y(), v.z(), w.x(), w.y(), w.z()};
    }
    _previousPose = s.actualTcpPose;
    _previousTime_s = t_s;
    s.robotMode = _robotMode;
    s.safetyMode = _safetyMode;
    s.runtimeState = runtimeState();
    s.programName = _interpreter.isRunning() ? _interpreter.programName() : _lastProgram;
    std::lock_guard<std::mutex> lock(_snapshotMutex);
    _snapshot = s;
}

} // namespace snapid::emulators
