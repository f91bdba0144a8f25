// SPDX-License-Identifier: Apache-2.0
#include "drivers/ur3/UrScriptSender.h"

#include <QLoggingCategory>

Q_LOGGING_CATEGORY(lcUrScriptSender, "snapid.ur3.secondary")

namespace snapid::ur3 {

UrScriptSender::UrScriptSender(QObject* parent) : QObject(parent), _socket(this), _connectTimer(this) {
    _connectTimer.setSingleShot(true);
    connect(&_socket, &QTcpSocket::connected, this, [this] {
        _connectTimer.stop();
        _socket.setSocketOption(QAbstractSocket::LowDelayOption, 1);
        emit connected();
    });
    connect(&_socket, &QTcpSocket::readyRead, this, [this] { _socket.readAll(); });
    connect(&_socket, &QTcpSocket::disconnected, this, [this] {
        if (!_closingOnPurpose)
            emit errorOccurred(tr("URScript: the robot at %1:%2 closed the secondary interface connection").arg(_host).arg(_port));
        emit disconnected();
    });
    connect(&_socket, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError error) {
        if (_closingOnPurpose || error == QAbstractSocket::RemoteHostClosedError) return;
        if (error == QAbstractSocket::ConnectionRefusedError)
            fail(tr("URScript: connection to %1:%2 refused (is the robot on, is this its address?)").arg(_host).arg(_port));
        else
            fail(tr("URScript: %1:%2: %3").arg(_host).arg(_port).arg(_socket.errorString()));
    });
    connect(&_connectTimer, &QTimer::timeout, this, [this] {
        fail(tr("URScript: %1:%2 did not answer (host unreachable?)").arg(_host).arg(_port));
    });
}

void UrScriptSender::fail(const QString& message) {
    qCWarning(lcUrScriptSender).noquote() << message;
    emit errorOccurred(message);
    disconnectFromRobot();
}

void UrScriptSender::connectToRobot(const QString& host, quint16 port, double connectTimeout_s) {
    disconnectFromRobot();
    _host = host;
    _port = port;
    _closingOnPurpose = false;
    _connectTimer.start(static_cast<int>(connectTimeout_s * 1000.0));
    _socket.connectToHost(host, port);
}

void UrScriptSender::disconnectFromRobot() {
    _closingOnPurpose = true;
    _connectTimer.stop();
    if (_socket.state() != QAbstractSocket::UnconnectedState) _socket.abort();
}

bool UrScriptSender::sendProgram(const QString& programText) {
    if (!isConnected()) return false;
    QByteArray bytes = programText.toUtf8();
    if (!bytes.endsWith('\n')) bytes += '\n';
    _socket.write(bytes);
    _socket.flush(); // to the OS now: a stop program must leave even if the process ends next
    return true;
}

} // namespace snapid::ur3
