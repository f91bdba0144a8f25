// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/DashboardClient.h"

#include <QLoggingCategory>

Q_LOGGING_CATEGORY(lcDashboardClient, "snapid.ur3.dashboard")

namespace snapid::ur3 {

using snapid::protocol::DashboardCommand;

DashboardClient::DashboardClient(QObject* parent) : QObject(parent), _socket(this), _timer(this) {
    _timer.setSingleShot(true);
    connect(&_socket, &QTcpSocket::readyRead, this, &DashboardClient::onReadyRead);
    connect(&_socket, &QTcpSocket::disconnected, this, [this] {
        const bool onPurpose = _closingOnPurpose;
        _greeted = false;
        _pending.clear();
        _timer.stop();
        if (!onPurpose) emit errorOccurred(tr("dashboard: the robot at %1:%2 closed the connection").arg(_host).arg(_port));
        emit disconnected();
    });
    connect(&_socket, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError error) {
        if (_closingOnPurpose || error == QAbstractSocket::RemoteHostClosedError) return;
        if (error == QAbstractSocket::ConnectionRefusedError)
            fail(tr("dashboard: connection to %1:%2 refused (is the robot on, is this its address?)").arg(_host).arg(_port));
        else
            fail(tr("dashboard: %1:%2: %3").arg(_host).arg(_port).arg(_socket.errorString()));
    });
    connect(&_timer, &QTimer::timeout, this, [this] {
        if (!_greeted)
            fail(tr("dashboard: %1:%2 sent no greeting within %3 s (host unreachable, or not a UR dashboard server?)")
                     .arg(_host).arg(_port).arg(_connectTimeout_s));
        else if (!_pending.empty())
            fail(tr("dashboard: no reply to '%1' within %2 s")
                     .arg(QString::fromUtf8(std::string(snapid::protocol::dashboardCommandText(_pending.front().command)).c_str()))
                     .arg(_replyTimeout_s));
    });
}

void DashboardClient::fail(const QString& message) {
    qCWarning(lcDashboardClient).noquote() << message;
    emit errorOccurred(message);
    disconnectFromRobot();
}

void DashboardClient::connectToRobot(const QString& host, quint16 port, double connectTimeout_s, double replyTimeout_s) {
    disconnectFromRobot();
    _host = host;
    _port = port;
    _connectTimeout_s = connectTimeout_s;
    _replyTimeout_s = replyTimeout_s;
    _closingOnPurpose = false;
    _timer.start(static_cast<int>(connectTimeout_s * 1000.0));
    _socket.connectToHost(host, port);
}

void DashboardClient::disconnectFromRobot() {
    _closingOnPurpose = true;
    _timer.stop();
    _pending.clear();
    _greeted = false;
    if (_socket.state() != QAbstractSocket::UnconnectedState) _socket.abort();
}

int DashboardClient::send(DashboardCommand command) {
    if (!_greeted) return 0;
    const int id = _nextId++;
    _pending.push_back({id, command});
    const std::string line = snapid::protocol::dashboardRequestLine(command);
    _socket.write(line.data(), static_cast<qint64>(line.size()));
    if (!_timer.isActive()) _timer.start(static_cast<int>(_replyTimeout_s * 1000.0));
    return id;
}

void DashboardClient::onReadyRead() {
    // A dashboard line is under 200 bytes; a peer sending more without a newline is not a UR
    // dashboard server, and buffering it would grow without bound.
    constexpr qint64 kMaxLineBytes = 4096;
    const auto tooLong = [this] {
        fail(tr("dashboard: %1:%2 sent a line longer than %3 bytes (not a UR dashboard server?)")
                 .arg(_host).arg(_port).arg(kMaxLineBytes));
    };
    if (!_socket.canReadLine() && _socket.bytesAvailable() > kMaxLineBytes) return tooLong();
    while (_socket.canReadLine()) {
        const QByteArray raw = _socket.readLine(kMaxLineBytes + 1);
        if (!raw.endsWith('\n')) return tooLong();
        const QString line = QString::fromUtf8(raw).trimmed();
        if (!_greeted) {
            if (!snapid::protocol::isDashboardGreeting(line.toStdString()))
                return fail(tr("dashboard: %1:%2 is not a UR dashboard server (it greeted \"%3\")").arg(_host).arg(_port).arg(line));
            _greeted = true;
            _timer.stop();
            emit connected();
            continue;
        }
        if (_pending.empty()) {
            qCWarning(lcDashboardClient).noquote() << "dashboard: ignored an unrequested line:" << line;
            continue;
        }
        const Pending p = _pending.front();
        _pending.pop_front();
        if (_pending.empty()) _timer.stop();
        else _timer.start(static_cast<int>(_replyTimeout_s * 1000.0));
        emit replyReceived(p.id, p.command, line);
    }
}

} // namespace snapid::ur3
