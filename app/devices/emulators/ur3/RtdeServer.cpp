// SPDX-License-Identifier: Apache-2.0
#include "emulators/ur3/RtdeServer.h"

#include "emulators/FaultClock.h"

#include "emulators/ur3/EmulatedUrController.h"
#include "emulators/ur3/EmulatedWorld.h"

#include <QLoggingCategory>
#include <QTcpSocket>
#include <QTimer>

#include <algorithm>
#include <map>
#include <optional>
#include <stdexcept>

Q_LOGGING_CATEGORY(lcRtdeServer, "snapid.emulator.ur3.rtde")

namespace snapid::emulators {

using namespace snapid::cell;
using namespace snapid::protocol;

struct RtdeServer::Session {
    QTcpSocket* socket = nullptr;
    RtdeFrameReader reader;
    std::uint16_t protocol = 1;
    std::optional<RtdeRecipe> output;
    double frequency_Hz = 125.0;
    double nextSend_s = 0.0;
    std::map<std::uint8_t, RtdeRecipe> inputs;
    bool started = false;
    double startedAt_s = 0.0;
    bool stalled = false;
};

namespace {

// "output_int_register_7" with prefix "output_int_register_" -> 7 (when in range).
std::optional<int> indexAfter(const std::string& name, const std::string& prefix, int lo, int hi) {
    if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return std::nullopt;
    int v = 0;
    for (std::size_t i = prefix.size(); i < name.size(); ++i) {
        if (name[i] < '0' || name[i] > '9' || v > 1000) return std::nullopt;
        v = v * 10 + (name[i] - '0');
    }
    if (v < lo || v > hi) return std::nullopt;
    return v;
}

std::optional<RtdeType> outputType(const std::string& n) {
    static const std::map<std::string, RtdeType> fixed{
        {"timestamp", RtdeType::Double},         {"actual_q", RtdeType::Vector6d},
        {"target_q", RtdeType::Vector6d},         {"actual_qd", RtdeType::Vector6d},
        {"actual_TCP_pose", RtdeType::Vector6d},  {"target_TCP_pose", RtdeType::Vector6d},
        {"actual_TCP_speed", RtdeType::Vector6d}, {"target_TCP_speed", RtdeType::Vector6d},
        {"actual_TCP_force", RtdeType::Vector6d}, {"robot_mode", RtdeType::Int32},
        {"safety_mode", RtdeType::Int32},         {"safety_status", RtdeType::Int32},
        {"runtime_state", RtdeType::Uint32},      {"speed_scaling", RtdeType::Double},
        {"target_speed_fraction", RtdeType::Double}};
    if (const auto it = fixed.find(n); it != fixed.end()) return it->second;
    if (indexAfter(n, "output_int_register_", 0, 47) || indexAfter(n, "input_int_register_", 0, 47)) return RtdeType::Int32;
    if (indexAfter(n, "output_double_register_", 0, 47) || indexAfter(n, "input_double_register_", 0, 47)) return RtdeType::Double;
    if (indexAfter(n, "output_bit_register_", 64, 127) || indexAfter(n, "input_bit_register_", 64, 127)) return RtdeType::Bool;
    return std::nullopt;
}

std::optional<RtdeType> inputType(const std::string& n) {
    if (indexAfter(n, "input_int_register_", 0, 47)) return RtdeType::Int32;
    if (indexAfter(n, "input_double_register_", 0, 47)) return RtdeType::Double;
    if (indexAfter(n, "input_bit_register_", 64, 127)) return RtdeType::Bool;
    return std::nullopt;
}

RtdeValue outputValue(const std::string& n, const UrControllerSnapshot& s, const UrRegisterBank& r) {
    if (n == "timestamp") return s.timestamp_s;
    if (n == "actual_q" || n == "target_q") return s.actualQ_rad;
    if (n == "actual_TCP_pose" || n == "target_TCP_pose") return s.actualTcpPose;
    if (n == "actual_TCP_speed" || n == "target_TCP_speed") return s.actualTcpSpeed;
    if (n == "actual_qd" || n == "actual_TCP_force") return std::array<double, 6>{};
    if (n == "robot_mode") return static_cast<std::int32_t>(s.robotMode);
    if (n == "safety_mode" || n == "safety_status") return static_cast<std::int32_t>(s.safetyMode);
    if (n == "runtime_state") return static_cast<std::uint32_t>(s.runtimeState);
    if (n == "speed_scaling" || n == "target_speed_fraction") return 1.0;
    if (auto i = indexAfter(n, "output_int_register_", 0, 47)) return r.outputInt(*i);
    if (auto i = indexAfter(n, "input_int_register_", 0, 47)) return r.inputInt(*i);
    if (auto i = indexAfter(n, "output_double_register_", 0, 47)) return r.outputDouble(*i);
    if (auto i = indexAfter(n, "input_double_register_", 0, 47)) return r.inputDouble(*i);
    if (auto i = indexAfter(n, "output_bit_register_", 64, 127)) return r.outputBit(*i);
    if (auto i = indexAfter(n, "input_bit_register_", 64, 127)) return r.inputBit(*i);
    return 0.0;
}

} // namespace

RtdeServer::RtdeServer(EmulatedUrController& controller, const RtdeServerSettings& settings,
                       const Ur3FaultInjection& faults, QObject* parent)
    : QObject(parent), _controller(controller), _settings(settings), _faults(faults) {
    connect(&_server, &QTcpServer::newConnection, this, &RtdeServer::onNewConnection);
    connect(&controller, &EmulatedUrController::cycleDone, this, &RtdeServer::onCycle);
    connect(&controller, &EmulatedUrController::textMessage, this,
            [this](int level, const QString& m, const QString& source) {
                for (auto& s : _sessions) sendText(*s, level, m.toStdString(), source.toStdString());
            });
}

RtdeServer::~RtdeServer() {
    // The sockets are children of _server, destroyed after _sessions: detach them from this first.
    for (auto& s : _sessions) QObject::disconnect(s->socket, nullptr, this, nullptr);
}

void RtdeServer::listen() {
    if (!_server.listen(_settings.bindAddress, _settings.port))
        throw std::runtime_error("UR3 emulator: cannot listen for RTDE on " + _settings.bindAddress.toString().toStdString() +
                                 ":" + std::to_string(_settings.port) + ": " + _server.errorString().toStdString());
    qCInfo(lcRtdeServer).noquote() << "RTDE server listening on" << _settings.bindAddress.toString() + ":" + QString::number(port())
                                   << (_settings.bindAddress.isLoopback() ? "(loopback only)" : "(reachable from the network)");
}

void RtdeServer::dropAllConnections() {
    std::vector<QTcpSocket*> sockets;
    for (auto& s : _sessions) sockets.push_back(s->socket);
    for (QTcpSocket* socket : sockets) socket->abort(); // abort() removes the session (disconnected)
}

RtdeServer::Session* RtdeServer::sessionOf(QTcpSocket* socket) {
    for (auto& s : _sessions)
        if (s->socket == socket) return s.get();
    return nullptr;
}

void RtdeServer::removeSession(QTcpSocket* socket) {
    _sessions.erase(std::remove_if(_sessions.begin(), _sessions.end(), [&](const auto& s) { return s->socket == socket; }),
                    _sessions.end());
    socket->deleteLater();
}

void RtdeServer::onNewConnection() {
    while (QTcpSocket* socket = _server.nextPendingConnection()) {
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        auto session = std::make_unique<Session>();
        session->socket = socket;
        _sessions.push_back(std::move(session));
        qCInfo(lcRtdeServer).noquote() << "RTDE client connected from" << socket->peerAddress().toString();
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] {
            const QByteArray bytes = socket->readAll();
            if (_faults.latency_ms > 0.0)
                QTimer::singleShot(static_cast<int>(_faults.latency_ms), socket, [this, socket, bytes] { onBytes(socket, bytes); });
            else
                onBytes(socket, bytes);
        });
        connect(socket, &QTcpSocket::disconnected, this, [this, socket] {
            qCInfo(lcRtdeServer) << "RTDE client disconnected";
            removeSession(socket);
        });
        emit clientConnected();
    }
}

void RtdeServer::onBytes(QTcpSocket* socket, const QByteArray& bytes) {
    Session* s = sessionOf(socket);
    if (!s) return;
    s->reader.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
    try {
        while (auto p = s->reader.next()) {
            handle(*s, *p);
            s = sessionOf(socket); // handle() may have closed it
            if (!s) return;
        }
    } catch (const std::exception& e) {
        qCWarning(lcRtdeServer).noquote() << "RTDE client sent a bad package, closing:" << e.what();
        if (Session* still = sessionOf(socket)) sendText(*still, static_cast<int>(RtdeMessageLevel::Error), e.what(), "RTDE");
        socket->disconnectFromHost();
    }
}

void RtdeServer::handle(Session& s, const RtdePackage& p) {
    const double now = _controller.world().time_s();
    switch (p.type) {
    case RtdePackageType::RequestProtocolVersion: {
        const std::uint16_t v = decodeRequestProtocolVersion(p);
        const bool ok = v >= 1 && v <= _settings.maxProtocolVersion;
        if (ok) s.protocol = v;
        send(s, encodeAcceptedReply(RtdePackageType::RequestProtocolVersion, ok));
        return;
    }
    case RtdePackageType::GetUrControlVersion:
        send(s, encodeUrControlVersionReply(_settings.controllerVersion));
        return;
    case RtdePackageType::SetupOutputs:
        setupOutputs(s, p);
        return;
    case RtdePackageType::SetupInputs:
        setupInputs(s, p);
        return;
    case RtdePackageType::Start: {
        const bool ok = s.output.has_value();
        if (ok && !s.started) {
            s.started = true;
            s.startedAt_s = now;
            s.nextSend_s = now;
            emit streamingStarted();
        }
        send(s, encodeAcceptedReply(RtdePackageType::Start, ok));
        return;
    }
    case RtdePackageType::Pause:
        s.started = false;
        send(s, encodeAcceptedReply(RtdePackageType::Pause, true));
        return;
    case RtdePackageType::DataPackage:
        receiveInputs(s, p, now);
        return;
    case RtdePackageType::TextMessage: {
        const RtdeTextMessage m = decodeTextMessage(p, s.protocol);
        qCInfo(lcRtdeServer).noquote() << "RTDE client message:" << QString::fromStdString(m.message);
        return;
    }
    }
}

void RtdeServer::setupOutputs(Session& s, const RtdePackage& p) {
    const RtdeOutputSetupRequest request = decodeSetupOutputsRequest(p, s.protocol);
    const double maxRate = _settings.controllerVersion.maxOutputFrequency_Hz();
    double f = s.protocol >= 2 ? request.frequency_Hz : maxRate;
    if (!(f > 0.0) || f > maxRate) {
        sendText(s, static_cast<int>(RtdeMessageLevel::Warning),
                 "output frequency " + std::to_string(f) + " Hz is outside (0, " + std::to_string(maxRate) + "]: using " +
                     std::to_string(maxRate) + " Hz", "RTDE");
        f = maxRate;
    }
    RtdeSetupReply reply;
    RtdeRecipe recipe;
    bool ok = true;
    for (const std::string& n : request.names) {
        const auto t = outputType(n);
        reply.typeNames.emplace_back(t ? std::string(rtdeTypeName(*t)) : "NOT_FOUND");
        ok = ok && t.has_value();
        if (t) {
            recipe.names.push_back(n);
            recipe.types.push_back(*t);
        }
    }
    if (ok) {
        reply.recipeId = recipe.id = _nextRecipeId++;
        s.output = recipe;
        s.frequency_Hz = f;
    }
    send(s, encodeSetupReply(RtdePackageType::SetupOutputs, s.protocol, reply));
}

void RtdeServer::setupInputs(Session& s, const RtdePackage& p) {
    const std::vector<std::string> names = decodeSetupInputsRequest(p);
    RtdeSetupReply reply;
    RtdeRecipe recipe;
    bool ok = true;
    for (const std::string& n : names) {
        const auto t = inputType(n);
        std::string typeName = t ? std::string(rtdeTypeName(*t)) : "NOT_FOUND";
        if (t && inputOwnedElsewhere(s, n)) typeName = "IN_USE";
        ok = ok && typeName != "NOT_FOUND" && typeName != "IN_USE";
        reply.typeNames.push_back(typeName);
        if (t) {
            recipe.names.push_back(n);
            recipe.types.push_back(*t);
        }
    }
    if (ok) {
        reply.recipeId = recipe.id = _nextRecipeId++;
        s.inputs[recipe.id] = recipe;
    }
    send(s, encodeSetupReply(RtdePackageType::SetupInputs, s.protocol, reply));
}

// Input registers written by the client, into the controller's register bank.
void RtdeServer::receiveInputs(Session& s, const RtdePackage& p, double now) {
    const std::uint8_t id = rtdeDataPackageRecipeId(p);
    const auto it = s.inputs.find(id);
    if (it == s.inputs.end()) {
        sendText(s, static_cast<int>(RtdeMessageLevel::Error),
                 "data package for unknown input recipe " + std::to_string(id), "RTDE");
        return;
    }
    const RtdeDataPackage data = decodeDataPackage(p, s.protocol, RtdeDataDirection::ClientToRobot, it->second);
    UrRegisterBank& reg = _controller.registers();
    for (std::size_t i = 0; i < data.values.size(); ++i) {
        const std::string& n = it->second.names[i];
        if (auto r = indexAfter(n, "input_int_register_", 0, 47)) reg.setInputInt(*r, std::get<std::int32_t>(data.values[i]), now);
        else if (auto r2 = indexAfter(n, "input_double_register_", 0, 47)) reg.setInputDouble(*r2, std::get<double>(data.values[i]));
        else if (auto r3 = indexAfter(n, "input_bit_register_", 64, 127)) reg.setInputBit(*r3, std::get<bool>(data.values[i]));
    }
}

bool RtdeServer::inputOwnedElsewhere(const Session& s, const std::string& name) const {
    if (std::find(_settings.inputsInUse.begin(), _settings.inputsInUse.end(), name) != _settings.inputsInUse.end())
        return true;
    for (const auto& other : _sessions) {
        if (other.get() == &s) continue;
        for (const auto& [id, recipe] : other->inputs)
            if (recipe.indexOf(name)) return true;
    }
    return false;
}

void RtdeServer::send(Session& s, const RtdeBytes& bytes) {
    const QByteArray data(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()));
    QTcpSocket* socket = s.socket;
    if (_faults.latency_ms > 0.0)
        QTimer::singleShot(static_cast<int>(_faults.latency_ms), socket, [socket, data] { socket->write(data); });
    else
        socket->write(data);
}

void RtdeServer::sendText(Session& s, int level, const std::string& message, const std::string& source) {
    RtdeTextMessage m;
    m.message = message.substr(0, 255);
    m.source = source.substr(0, 255);
    m.level = static_cast<RtdeMessageLevel>(std::clamp(level, 0, 3));
    send(s, encodeTextMessage(s.protocol, m));
}

void RtdeServer::onCycle(double t_s) {
    const UrControllerSnapshot snapshot = _controller.snapshot();
    for (auto& s : _sessions) {
        if (!s->started || !s->output || s->stalled) continue;
        if (_faults.stallRtdeAfter_s > 0.0 && !_stallFired && t_s - s->startedAt_s >= _faults.stallRtdeAfter_s) {
            _stallFired = true;
            s->stalled = true;
            qCWarning(lcRtdeServer).noquote() << "injected fault: RTDE stream stalled" << monotonicStamp();
            continue;
        }
        if (t_s + 1e-9 < s->nextSend_s) continue;
        const double period = 1.0 / s->frequency_Hz;
        s->nextSend_s += period;
        if (s->nextSend_s <= t_s) s->nextSend_s = t_s + period; // fell behind: skip, send the newest
        std::vector<RtdeValue> values;
        values.reserve(s->output->names.size());
        for (const std::string& n : s->output->names) values.push_back(outputValue(n, snapshot, _controller.registers()));
        send(*s, encodeDataPackage(s->protocol, RtdeDataDirection::RobotToClient, *s->output, values));
        ++_dataPackagesSent;
    }
}

} // namespace snapid::emulators
