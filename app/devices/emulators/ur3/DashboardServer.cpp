// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/DashboardServer.h"

#include "protocol/ur/DashboardProtocol.h"
#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QLoggingCategory>
#include <QPointer>
#include <QTcpSocket>
#include <QTimer>

#include <charconv>
#include <stdexcept>

Q_LOGGING_CATEGORY(lcDashboardServer, "snapid.emulator.ur3.dashboard")

namespace snapid::emulators {

using namespace snapid::cell;
using namespace snapid::protocol;

DashboardServer::DashboardServer(EmulatedUrController& controller, const DashboardServerSettings& settings, QObject* parent)
    : QObject(parent), _controller(controller), _settings(settings) {
    connect(&_server, &QTcpServer::newConnection, this, &DashboardServer::onNewConnection);
}

void DashboardServer::listen() {
    if (!_server.listen(_settings.bindAddress, _settings.port))
        throw std::runtime_error("UR3 emulator: cannot listen for the dashboard on " +
                                 _settings.bindAddress.toString().toStdString() + ":" + std::to_string(_settings.port) + ": " +
                                 _server.errorString().toStdString());
    qCInfo(lcDashboardServer).noquote() << "dashboard server listening on"
                                        << _settings.bindAddress.toString() + ":" + QString::number(port())
                                        << (_settings.bindAddress.isLoopback() ? "(loopback only)" : "(reachable from the network)");
}

void DashboardServer::dropAllConnections() {
    for (QTcpSocket* socket : _server.findChildren<QTcpSocket*>()) socket->abort();
}

void DashboardServer::onNewConnection() {
    while (QTcpSocket* socket = _server.nextPendingConnection()) {
        connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        socket->write(QByteArray(kDashboardGreeting.data(), static_cast<qsizetype>(kDashboardGreeting.size())) + '\n');
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] {
            while (socket->canReadLine()) {
                const std::string line = socket->readLine().toStdString();
                bool close = false;
                const QByteArray answer = QByteArray::fromStdString(reply(line, close)) + '\n';
                auto deliver = [socket, answer, close] {
                    socket->write(answer);
                    if (close) socket->disconnectFromHost();
                };
                if (_settings.latency_ms > 0.0) QTimer::singleShot(static_cast<int>(_settings.latency_ms), socket, deliver);
                else deliver();
            }
        });
    }
}

// Emulator-only commands, the part supply of the virtual cell (a real controller answers "could
// not understand"): a campaign over the wire resets the part between trials as
// VirtualCell::resetPart does, and asks whether it seated as CellFixture::partSeated does.
std::string DashboardServer::emulatorCommand(const std::string& command) {
    if (command.rfind("reset-part ", 0) == 0) {
        const std::string seedText = command.substr(11);
        std::uint64_t seed = 0;
        const auto [end, error] = std::from_chars(seedText.data(), seedText.data() + seedText.size(), seed);
        if (error != std::errc() || end != seedText.data() + seedText.size())
            return "Failed to execute: snapid reset-part needs an unsigned seed";
        if (_controller.interpreter().isRunning()) return "Failed to execute: a program is running";
        _controller.world().modify([seed](snapid::cell::VirtualCellWorld& w) { w.resetPart(seed); });
        return "part reset, seed " + std::to_string(seed);
    }
    if (command == "part-seated") {
        const bool seated = _controller.world().inspect([](const snapid::cell::VirtualCellWorld& w) { return w.seated(); });
        return std::string("part seated: ") + (seated ? "true" : "false");
    }
    return "could not understand: 'snapid " + command + "'";
}

std::string DashboardServer::reply(const std::string& rawLine, bool& close) {
    std::string line = rawLine;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) line.pop_back();
    qCDebug(lcDashboardServer).noquote() << "dashboard command:" << QString::fromStdString(line);
    if (line == "quit") {
        close = true;
        return "Disconnected";
    }
    if (line == "running") return std::string("Program running: ") + (_controller.interpreter().isRunning() ? "true" : "false");
    if (line.rfind("snapid ", 0) == 0) return emulatorCommand(line.substr(7));
    const auto command = parseDashboardRequestLine(line);
    if (!command) return "could not understand: '" + line + "'";
    const UrControllerSnapshot s = _controller.snapshot();
    auto action = [&](bool ok) {
        return ok ? std::string(dashboardSuccessReply(*command))
                  : "Failed to execute: " + std::string(dashboardCommandText(*command));
    };
    switch (*command) {
    case DashboardCommand::PowerOn: return action(_controller.powerOn());
    case DashboardCommand::PowerOff: return action(_controller.powerOff());
    case DashboardCommand::BrakeRelease: return action(_controller.releaseBrakes());
    case DashboardCommand::Play: return action(_controller.play());
    case DashboardCommand::Stop: return action(_controller.stopProgram());
    case DashboardCommand::RobotMode: return formatRobotModeReply(s.robotMode);
    case DashboardCommand::SafetyMode: return formatSafetyModeReply(s.safetyMode);
    case DashboardCommand::SafetyStatus: return formatSafetyStatusReply(s.safetyMode);
    case DashboardCommand::ProgramState: {
        DashboardProgramState state;
        state.state = s.runtimeState == UrRuntimeState::Playing  ? DashboardProgramRunState::Playing
                      : s.runtimeState == UrRuntimeState::Paused ? DashboardProgramRunState::Paused
                                                                 : DashboardProgramRunState::Stopped;
        state.programName = s.programName;
        return formatProgramStateReply(state);
    }
    case DashboardCommand::ClosePopup:
    case DashboardCommand::CloseSafetyPopup: return action(true);
    case DashboardCommand::UnlockProtectiveStop: return action(_controller.unlockProtectiveStop());
    case DashboardCommand::PolyscopeVersion: return _settings.polyscopeVersionReply;
    case DashboardCommand::GetRobotModel: return _settings.robotModel;
    }
    return "could not understand: '" + line + "'";
}

} // namespace snapid::emulators
