// SPDX-License-Identifier: Apache-2.0
// Sends URScript program text to the UR secondary interface (port 30002).
#pragma once

#include <QObject>
#include <QString>
#include <QTcpSocket>
#include <QTimer>

namespace snapid::ur3 {

/// Keeps one connection open (UR advises against one socket per script) and discards the robot
/// state messages the interface publishes. Lives on one thread with an event loop.
class UrScriptSender : public QObject {
    Q_OBJECT
public:
    explicit UrScriptSender(QObject* parent = nullptr);

    void connectToRobot(const QString& host, quint16 port, double connectTimeout_s = 3.0);
    void disconnectFromRobot();
    bool isConnected() const { return _socket.state() == QAbstractSocket::ConnectedState; }
    /// Writes the program (a '\n' is appended if missing); false when not connected.
    bool sendProgram(const QString& programText);

signals:
    void connected();
    void disconnected();
    void errorOccurred(const QString& message);

private:
    void fail(const QString& message);

    QTcpSocket _socket;
    QTimer _connectTimer;
    QString _host;
    quint16 _port = 0;
    bool _closingOnPurpose = false;
};

} // namespace snapid::ur3
