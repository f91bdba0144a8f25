// SPDX-License-Identifier: Apache-2.0
// RTDE client (port 30004) on Qt Network: protocol v2 with v1 fallback, controller version, output
// and input recipes, start/pause, state packages and text messages as signals.
#pragma once

#include "protocol/ur/RtdeProtocol.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTcpSocket>
#include <QTimer>

#include <string>
#include <vector>

namespace snapid::ur3 {

struct RtdeClientSettings {
    double frequency_Hz = 0.0;            ///< 0: the controller's maximum; capped to it
    std::vector<std::string> outputs;     ///< output recipe field names
    std::vector<std::string> inputs;      ///< input recipe field names (none: no input recipe)
    double connectTimeout_s = 3.0;
    double replyTimeout_s = 2.0;
    double stallTimeout_s = 0.250;        ///< no data package for this long while streaming: streamStalled()
};

/// Asynchronous; lives on one thread with an event loop (all signals come from it). After an error
/// during the handshake the connection is closed; errors are one line a user understands.
class RtdeClient : public QObject {
    Q_OBJECT
public:
    enum class State { Disconnected, Connecting, Negotiating, Configuring, Streaming, Paused };
    Q_ENUM(State)

    explicit RtdeClient(QObject* parent = nullptr);

    void connectToRobot(const QString& host, quint16 port, const RtdeClientSettings& settings);
    void disconnectFromRobot();
    /// Pauses / restarts the output stream ('P' / 'S').
    void pause();
    void start();

    State state() const { return _state; }
    std::uint16_t protocolVersion() const { return _protocol; }
    const snapid::protocol::UrControlVersion& controllerVersion() const { return _version; }
    /// The rate the robot was asked for (v1: the controller's maximum).
    double frequency_Hz() const { return _frequency_Hz; }
    const snapid::protocol::RtdeRecipe& outputRecipe() const { return _output; }
    const snapid::protocol::RtdeRecipe& inputRecipe() const { return _input; }
    /// Sends one input data package (values in the order of the input recipe). False when not
    /// streaming or without an input recipe.
    bool sendInputs(const std::vector<snapid::protocol::RtdeValue>& values);
    long long packagesReceived() const { return _packagesReceived; }

signals:
    void stateChanged(snapid::ur3::RtdeClient::State state);
    /// Handshake done, the robot streams state.
    void ready();
    void dataReceived(const std::vector<snapid::protocol::RtdeValue>& values);
    void textMessageReceived(const QString& message, const QString& source, int level);
    void errorOccurred(const QString& message);
    /// No data package for stallTimeout_s while streaming (once per stall).
    void streamStalled(double silence_s);
    void disconnected();

private:
    enum class Awaiting { Nothing, Version, ControllerVersion, Outputs, Inputs, Start, Pause };
    void setState(State s);
    void fail(const QString& message);
    void sendPackage(const snapid::protocol::RtdeBytes& bytes, Awaiting awaiting);
    void onConnected();
    void onReadyRead();
    void onSocketError(QAbstractSocket::SocketError error);
    void handle(const snapid::protocol::RtdePackage& p);
    std::optional<snapid::protocol::RtdePackageType> awaitedReply() const;
    void handleReply(const snapid::protocol::RtdePackage& p);
    void requestOutputs();

    QTcpSocket _socket;
    QTimer _replyTimer;
    QTimer _stallTimer;
    QElapsedTimer _sinceData;
    bool _stallReported = false;
    QString _host;
    quint16 _port = 0;
    RtdeClientSettings _settings;
    snapid::protocol::RtdeFrameReader _reader;
    State _state = State::Disconnected;
    Awaiting _awaiting = Awaiting::Nothing;
    std::uint16_t _protocol = 2;
    snapid::protocol::UrControlVersion _version;
    double _frequency_Hz = 0.0;
    snapid::protocol::RtdeRecipe _output, _input;
    long long _packagesReceived = 0;
    bool _closingOnPurpose = false;
};

} // namespace snapid::ur3
