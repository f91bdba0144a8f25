// SPDX-License-Identifier: Apache-2.0
// The emulated controller's secondary interface (port 30002): receives URScript program text and
// starts each complete `def ... end` program in the interpreter.
#pragma once

#include <QHostAddress>
#include <QObject>
#include <QTcpServer>

class QTcpSocket;

namespace snapid::emulators {

class EmulatedUrController;

struct SecondaryServerSettings {
    QHostAddress bindAddress = QHostAddress::LocalHost;
    quint16 port = 30002; ///< 0: any free port
};

/// A program is complete at a line `end` in column 1 after a `def name():` line
/// (docs/protocols.md §2.2); it then replaces the running program. A program text over
/// kUrScriptMaxProgramBytes is refused and its connection closed. The real interface also
/// publishes robot state messages at 10 Hz; the emulator sends none (SnapID reads state over RTDE).
class SecondaryServer : public QObject {
    Q_OBJECT
public:
    SecondaryServer(EmulatedUrController& controller, const SecondaryServerSettings& settings, QObject* parent = nullptr);

    void listen(); ///< throws std::runtime_error naming the address, port and reason on failure
    quint16 port() const { return _server.serverPort(); }
    void dropAllConnections();
    /// Programs received (complete or refused) since start.
    int programsReceived() const { return _programsReceived; }

signals:
    /// `error` is empty when the program started.
    void programReceived(const QString& name, const QString& error);

private:
    void onNewConnection();
    void onLine(QTcpSocket* socket, const QByteArray& line);
    void refuseOversized(QTcpSocket* socket);

    EmulatedUrController& _controller;
    SecondaryServerSettings _settings;
    QTcpServer _server;
    int _programsReceived = 0;
};

} // namespace snapid::emulators
