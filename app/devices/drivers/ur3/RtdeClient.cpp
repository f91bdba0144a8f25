// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/RtdeClient.h"

#include <QLoggingCategory>

#include <algorithm>

Q_LOGGING_CATEGORY(lcRtdeClient, "snapid.ur3.rtde")

namespace snapid::ur3 {

using namespace snapid::protocol;

namespace {
QString packageName(RtdePackageType t) { return QString::fromStdString(rtdePackageTypeDescription(static_cast<std::uint8_t>(t))); }
}

RtdeClient::RtdeClient(QObject* parent) : QObject(parent), _socket(this), _replyTimer(this), _stallTimer(this) {
    _replyTimer.setSingleShot(true);
    connect(&_socket, &QTcpSocket::connected, this, &RtdeClient::onConnected);
    connect(&_socket, &QTcpSocket::readyRead, this, &RtdeClient::onReadyRead);
    connect(&_socket, &QTcpSocket::errorOccurred, this, &RtdeClient::onSocketError);
    connect(&_socket, &QTcpSocket::disconnected, this, [this] {
        const bool onPurpose = _closingOnPurpose;
        setState(State::Disconnected);
        _stallTimer.stop();
        _replyTimer.stop();
        if (!onPurpose) emit errorOccurred(tr("RTDE: the robot at %1:%2 closed the connection").arg(_host).arg(_port));
        emit disconnected();
    });
    connect(&_replyTimer, &QTimer::timeout, this, [this] {
        if (_state == State::Connecting)
            fail(tr("RTDE: %1:%2 did not answer within %3 s (host unreachable, or not a UR controller?)")
                     .arg(_host).arg(_port).arg(_settings.connectTimeout_s));
        else
            fail(tr("RTDE: the robot did not reply within %1 s during the handshake").arg(_settings.replyTimeout_s));
    });
    _stallTimer.setInterval(10);
    connect(&_stallTimer, &QTimer::timeout, this, [this] {
        if (_state != State::Streaming) return;
        const double silence_s = static_cast<double>(_sinceData.elapsed()) / 1000.0;
        if (silence_s > _settings.stallTimeout_s && !_stallReported) {
            _stallReported = true;
            emit errorOccurred(tr("RTDE: no robot state for %1 ms (stream stalled)").arg(std::lround(silence_s * 1000.0)));
            emit streamStalled(silence_s);
        }
    });
}

void RtdeClient::setState(State s) {
    if (_state == s) return;
    _state = s;
    emit stateChanged(s);
}

void RtdeClient::fail(const QString& message) {
    qCWarning(lcRtdeClient).noquote() << message;
    emit errorOccurred(message);
    disconnectFromRobot();
}

void RtdeClient::connectToRobot(const QString& host, quint16 port, const RtdeClientSettings& settings) {
    disconnectFromRobot();
    _host = host;
    _port = port;
    _settings = settings;
    _reader.reset();
    _protocol = kRtdeNewestProtocolVersion;
    _packagesReceived = 0;
    _closingOnPurpose = false;
    setState(State::Connecting);
    _replyTimer.start(static_cast<int>(settings.connectTimeout_s * 1000.0));
    _socket.connectToHost(host, port);
}

void RtdeClient::disconnectFromRobot() {
    _closingOnPurpose = true;
    _replyTimer.stop();
    _stallTimer.stop();
    _awaiting = Awaiting::Nothing;
    if (_socket.state() != QAbstractSocket::UnconnectedState) _socket.abort();
    setState(State::Disconnected);
}

void RtdeClient::pause() {
    if (_state == State::Streaming) sendPackage(encodePauseRequest(), Awaiting::Pause);
}

void RtdeClient::start() {
    if (_state == State::Paused) sendPackage(encodeStartRequest(), Awaiting::Start);
}

void RtdeClient::sendPackage(const RtdeBytes& bytes, Awaiting awaiting) {
    _awaiting = awaiting;
    if (awaiting != Awaiting::Nothing) _replyTimer.start(static_cast<int>(_settings.replyTimeout_s * 1000.0));
    _socket.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
}

bool RtdeClient::sendInputs(const std::vector<RtdeValue>& values) {
    if ((_state != State::Streaming && _state != State::Paused) || _input.names.empty()) return false;
    const RtdeBytes bytes = encodeDataPackage(_protocol, RtdeDataDirection::ClientToRobot, _input, values);
    _socket.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
    _socket.flush(); // to the OS now: a "finish" (stopl) must leave even if the process ends next
    return true;
}

void RtdeClient::onConnected() {
    _socket.setSocketOption(QAbstractSocket::LowDelayOption, 1);
    setState(State::Negotiating);
    sendPackage(encodeRequestProtocolVersion(_protocol), Awaiting::Version);
}

void RtdeClient::onSocketError(QAbstractSocket::SocketError error) {
    if (_closingOnPurpose || error == QAbstractSocket::RemoteHostClosedError) return; // disconnected() reports it
    QString message;
    switch (error) {
    case QAbstractSocket::ConnectionRefusedError:
        message = tr("RTDE: connection to %1:%2 refused (is the robot on, is this its address, is port %2 open?)").arg(_host).arg(_port);
        break;
    case QAbstractSocket::HostNotFoundError: message = tr("RTDE: host %1 not found").arg(_host); break;
    default: message = tr("RTDE: %1:%2: %3").arg(_host).arg(_port).arg(_socket.errorString());
    }
    fail(message);
}

void RtdeClient::onReadyRead() {
    const QByteArray bytes = _socket.readAll();
    _reader.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
    try {
        while (auto p = _reader.next()) {
            handle(*p);
            if (_state == State::Disconnected) return;
        }
    } catch (const std::exception& e) {
        fail(tr("RTDE: the robot sent a package SnapID cannot read: %1").arg(QString::fromUtf8(e.what())));
    }
}

void RtdeClient::requestOutputs() {
    const double maxRate = _version.maxOutputFrequency_Hz();
    _frequency_Hz = _settings.frequency_Hz > 0.0 ? std::min(_settings.frequency_Hz, maxRate) : maxRate;
    if (_protocol < 2) _frequency_Hz = maxRate; // v1 carries no frequency: the robot's maximum
    sendPackage(encodeSetupOutputsRequest(_protocol, _frequency_Hz, _settings.outputs), Awaiting::Outputs);
}

void RtdeClient::handle(const RtdePackage& p) {
    if (p.type == RtdePackageType::TextMessage) {
        const RtdeTextMessage m = decodeTextMessage(p, _protocol);
        emit textMessageReceived(QString::fromStdString(m.message), QString::fromStdString(m.source), static_cast<int>(m.level));
        return;
    }
    if (p.type == RtdePackageType::DataPackage) {
        if (_state != State::Streaming) return;
        const RtdeDataPackage data = decodeDataPackage(p, _protocol, RtdeDataDirection::RobotToClient, _output);
        ++_packagesReceived;
        _sinceData.restart();
        _stallReported = false;
        emit dataReceived(data.values);
        return;
    }
    // A reply: it must be the one awaited.
    const std::optional<RtdePackageType> expected = awaitedReply();
    if (!expected || *expected != p.type) {
        qCWarning(lcRtdeClient).noquote() << "RTDE: ignored an unexpected" << packageName(p.type);
        return;
    }
    _replyTimer.stop();
    _awaiting = Awaiting::Nothing;
    handleReply(p);
}

std::optional<RtdePackageType> RtdeClient::awaitedReply() const {
    switch (_awaiting) {
    case Awaiting::Version: return RtdePackageType::RequestProtocolVersion;
    case Awaiting::ControllerVersion: return RtdePackageType::GetUrControlVersion;
    case Awaiting::Outputs: return RtdePackageType::SetupOutputs;
    case Awaiting::Inputs: return RtdePackageType::SetupInputs;
    case Awaiting::Start: return RtdePackageType::Start;
    case Awaiting::Pause: return RtdePackageType::Pause;
    case Awaiting::Nothing: return std::nullopt;
    }
    return std::nullopt;
}

void RtdeClient::handleReply(const RtdePackage& p) {
    switch (p.type) {
    case RtdePackageType::RequestProtocolVersion:
        if (decodeAcceptedReply(p, p.type)) {
            setState(State::Configuring);
            sendPackage(encodeGetUrControlVersionRequest(), Awaiting::ControllerVersion);
        } else if (const auto older = rtdeFallbackProtocolVersion(_protocol)) {
            qCInfo(lcRtdeClient) << "RTDE protocol" << _protocol << "refused, trying" << *older;
            _protocol = *older;
            sendPackage(encodeRequestProtocolVersion(_protocol), Awaiting::Version);
        } else {
            fail(tr("RTDE: the controller accepts neither protocol version 2 nor 1"));
        }
        return;
    case RtdePackageType::GetUrControlVersion:
        _version = decodeUrControlVersionReply(p);
        qCInfo(lcRtdeClient).noquote() << "RTDE protocol" << _protocol << "controller" << QString::fromStdString(_version.text());
        if (_settings.frequency_Hz > _version.maxOutputFrequency_Hz())
            emit textMessageReceived(tr("RTDE: %1 Hz is above this controller's %2 Hz; using %2 Hz")
                                         .arg(_settings.frequency_Hz).arg(_version.maxOutputFrequency_Hz()),
                                     QStringLiteral("SnapID"), static_cast<int>(RtdeMessageLevel::Warning));
        requestOutputs();
        return;
    case RtdePackageType::SetupOutputs: {
        const RtdeRecipeSetupResult r = interpretSetupReply(p.type, _settings.outputs, decodeSetupReply(p, p.type, _protocol));
        if (!r.ok()) return fail(tr("RTDE: %1").arg(QString::fromStdString(r.errorText())));
        _output = *r.recipe;
        if (!_settings.inputs.empty())
            sendPackage(encodeSetupInputsRequest(_settings.inputs), Awaiting::Inputs);
        else
            sendPackage(encodeStartRequest(), Awaiting::Start);
        return;
    }
    case RtdePackageType::SetupInputs: {
        const RtdeRecipeSetupResult r = interpretSetupReply(p.type, _settings.inputs, decodeSetupReply(p, p.type, _protocol));
        if (!r.ok()) return fail(tr("RTDE: %1").arg(QString::fromStdString(r.errorText())));
        _input = *r.recipe;
        sendPackage(encodeStartRequest(), Awaiting::Start);
        return;
    }
    case RtdePackageType::Start:
        if (!decodeAcceptedReply(p, p.type)) return fail(tr("RTDE: the robot refused to start streaming"));
        _sinceData.start();
        _stallReported = false;
        _stallTimer.start();
        setState(State::Streaming);
        emit ready();
        return;
    case RtdePackageType::Pause:
        if (decodeAcceptedReply(p, p.type)) setState(State::Paused);
        return;
    default: return;
    }
}

} // namespace snapid::ur3
