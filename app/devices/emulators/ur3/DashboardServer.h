// SPDX-License-Identifier: Apache-2.0
// The emulated controller's dashboard server (port 29999): the greeting, then one reply line per
// command line, acting on the emulated controller.
#pragma once

#include <QHostAddress>
#include <QObject>
#include <QTcpServer>

#include <string>

class QTcpSocket;

namespace snapid::emulators {

class EmulatedUrController;

struct DashboardServerSettings {
    QHostAddress bindAddress = QHostAddress::LocalHost;
    quint16 port = 29999; ///< 0: any free port
    std::string robotModel = "UR3";
    std::string polyscopeVersionReply = "URSoftware 3.15.7.106331 (Mar 03 2023)";
    double latency_ms = 0.0; ///< added before every reply (fault injection)
};

class DashboardServer : public QObject {
    Q_OBJECT
public:
    DashboardServer(EmulatedUrController& controller, const DashboardServerSettings& settings, QObject* parent = nullptr);

    /// Listens; throws std::runtime_error naming the address, port and reason on failure.
    void listen();
    quint16 port() const { return _server.serverPort(); }
    void dropAllConnections();

    /// The reply line (without its newline) to one request line; `close` is set for `quit`.
    /// Public for the fuzz target (tests/fuzz/fuzz_dashboard_server.cpp), which calls it without a socket.
    std::string reply(const std::string& line, bool& close);

private:
    void onNewConnection();
    std::string emulatorCommand(const std::string& command);

    EmulatedUrController& _controller;
    DashboardServerSettings _settings;
    QTcpServer _server;
};

} // namespace snapid::emulators
