// SPDX-License-Identifier: Apache-2.0
// The emulated controller's RTDE server (port 30004): version negotiation, recipes, start/pause,
// output data packages at each client's frequency, input packages into the register bank.
#pragma once

#include "protocol/ur/RtdeProtocol.h"
#include "emulators/ur3/Ur3FaultInjection.h"

#include <QHostAddress>
#include <QObject>
#include <QTcpServer>

#include <memory>
#include <string>
#include <vector>

class QTcpSocket;

namespace snapid::emulators {

class EmulatedUrController;

struct RtdeServerSettings {
    QHostAddress bindAddress = QHostAddress::LocalHost;
    quint16 port = 30004;                 ///< 0: any free port (see RtdeServer::port())
    snapid::protocol::UrControlVersion controllerVersion{3, 15, 7, 106331};
    std::uint16_t maxProtocolVersion = 2; ///< 1 emulates an old controller (the client falls back)
    std::vector<std::string> inputsInUse; ///< inputs "owned by a fieldbus": setup answers IN_USE
};

/// Serves any number of clients. Runs on the emulator's thread, driven by the controller's
/// cycleDone() signal.
class RtdeServer : public QObject {
    Q_OBJECT
public:
    RtdeServer(EmulatedUrController& controller, const RtdeServerSettings& settings,
               const Ur3FaultInjection& faults, QObject* parent = nullptr);
    ~RtdeServer() override;

    /// Listens; throws std::runtime_error naming the address, port and reason on failure.
    void listen();
    quint16 port() const { return _server.serverPort(); }
    /// Closes every client connection (fault injection).
    void dropAllConnections();
    int clientCount() const { return static_cast<int>(_sessions.size()); }
    /// Output data packages sent since start (all clients).
    long long dataPackagesSent() const { return _dataPackagesSent; }

signals:
    void clientConnected();
    void streamingStarted();

private:
    struct Session;
    void onNewConnection();
    void onBytes(QTcpSocket* socket, const QByteArray& bytes);
    void handle(Session& s, const snapid::protocol::RtdePackage& p);
    void setupOutputs(Session& s, const snapid::protocol::RtdePackage& p);
    void setupInputs(Session& s, const snapid::protocol::RtdePackage& p);
    void receiveInputs(Session& s, const snapid::protocol::RtdePackage& p, double now_s);
    void onCycle(double t_s);
    void send(Session& s, const snapid::protocol::RtdeBytes& bytes);
    void sendText(Session& s, int level, const std::string& message, const std::string& source);
    Session* sessionOf(QTcpSocket* socket);
    void removeSession(QTcpSocket* socket);
    bool inputOwnedElsewhere(const Session& s, const std::string& name) const;

    EmulatedUrController& _controller;
    RtdeServerSettings _settings;
    Ur3FaultInjection _faults;
    QTcpServer _server;
    std::vector<std::unique_ptr<Session>> _sessions;
    std::uint8_t _nextRecipeId = 1;
    bool _stallFired = false;
    long long _dataPackagesSent = 0;
};

} // namespace snapid::emulators
