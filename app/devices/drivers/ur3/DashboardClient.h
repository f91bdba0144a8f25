// SPDX-License-Identifier: Apache-2.0
// Dashboard client (port 29999) on Qt Network: one command line out, one reply line back, in order.
#pragma once

#include "protocol/ur/DashboardProtocol.h"

#include <QObject>
#include <QString>
#include <QTcpSocket>
#include <QTimer>

#include <deque>

namespace snapid::ur3 {

/// Asynchronous; lives on one thread with an event loop. Each send() returns a request id; its
/// reply arrives as replyReceived(id, command, line). Commands are answered in the order sent.
class DashboardClient : public QObject {
    Q_OBJECT
public:
    explicit DashboardClient(QObject* parent = nullptr);

    void connectToRobot(const QString& host, quint16 port, double connectTimeout_s = 3.0, double replyTimeout_s = 2.0);
    void disconnectFromRobot();
    /// True once the server's greeting arrived.
    bool isConnected() const { return _greeted; }

    /// Queues a command; returns its request id (0 when not connected).
    int send(snapid::protocol::DashboardCommand command);

    int powerOn() { return send(snapid::protocol::DashboardCommand::PowerOn); }
    int powerOff() { return send(snapid::protocol::DashboardCommand::PowerOff); }
    int releaseBrakes() { return send(snapid::protocol::DashboardCommand::BrakeRelease); }
    int play() { return send(snapid::protocol::DashboardCommand::Play); }
    int stop() { return send(snapid::protocol::DashboardCommand::Stop); }
    int requestRobotMode() { return send(snapid::protocol::DashboardCommand::RobotMode); }
    int requestSafetyStatus() { return send(snapid::protocol::DashboardCommand::SafetyStatus); }
    int requestProgramState() { return send(snapid::protocol::DashboardCommand::ProgramState); }
    int closePopups() { send(snapid::protocol::DashboardCommand::ClosePopup); return send(snapid::protocol::DashboardCommand::CloseSafetyPopup); }
    int requestRobotModel() { return send(snapid::protocol::DashboardCommand::GetRobotModel); }
    int requestSoftwareVersion() { return send(snapid::protocol::DashboardCommand::PolyscopeVersion); }
    /// Releases a protective stop. Call it only on an explicit user action (the cause must have been
    /// inspected); nothing in SnapID calls it automatically.
    int unlockProtectiveStop() { return send(snapid::protocol::DashboardCommand::UnlockProtectiveStop); }

signals:
    void connected();
    void disconnected();
    void replyReceived(int requestId, snapid::protocol::DashboardCommand command, const QString& line);
    void errorOccurred(const QString& message);

private:
    struct Pending { int id; snapid::protocol::DashboardCommand command; };
    void onReadyRead();
    void fail(const QString& message);

    QTcpSocket _socket;
    QTimer _timer;
    QString _host;
    quint16 _port = 0;
    double _connectTimeout_s = 3.0;
    double _replyTimeout_s = 2.0;
    bool _greeted = false;
    bool _closingOnPurpose = false;
    std::deque<Pending> _pending;
    int _nextId = 1;
};

} // namespace snapid::ur3
