// SPDX-License-Identifier: Apache-2.0
// The Robotiq URCap's FT300 stream server (port 63351): "( Fx , Fy , Fz , Mx , My , Mz )" text.
#pragma once

#include "protocol/ft300/Ft300Range.h"
#include "emulators/ft300/FramePacer.h"
#include "emulators/ft300/Ft300EmulatorFaults.h"
#include "emulators/ft300/Ft300ReadingSource.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <list>
#include <random>

class QTcpServer;
class QTcpSocket;

namespace snapid::emulators {

struct Ft300TcpEmulatorSettings {
    /// Loopback unless asked: nothing listens on another interface by default.
    QHostAddress bindAddress = QHostAddress(QHostAddress::LocalHost);
    quint16 port = 63351; ///< 0: any free port (see Ft300TcpEmulator::port())
    double rate_Hz = 100.0;
    Ft300EmulatorFaults faults; ///< times count from each client's connection
    std::uint64_t seed = 1;
};

/// Plays the URCap's stream server: every connected client gets one tuple per frame, printf
/// "%f", no line ends (docs/protocols.md §6.9). Runs on the thread that owns it; the source is
/// called there at the frame rate.
class Ft300TcpEmulator : public QObject {
    Q_OBJECT
public:
    explicit Ft300TcpEmulator(const Ft300TcpEmulatorSettings& settings = {},
                              QObject* parent = nullptr);
    ~Ft300TcpEmulator() override;

    /// Starts listening; false with errorString() ("address in use" etc.).
    bool start();
    void stop();
    bool isListening() const;
    /// The port listened on (the chosen one when the settings asked for 0).
    quint16 port() const;
    QHostAddress address() const { return _settings.bindAddress; }
    /// One line for the user: address, port, and whether it is loopback only.
    QString description() const;
    QString errorString() const { return _error; }

    void setSource(Ft300ReadingSource source);

    // Faults at run time, on top of the settings.
    void setStalled(bool stalled);
    void setSaturated(bool saturated) { _saturated = saturated; }
    /// Closes every client connection now (the server keeps listening).
    void dropClients();
    /// The next `tuples` tuples carry a field that is not a number.
    void corruptNextTuples(int tuples) { _corruptLeft += tuples; }
    void clearPeriodicFaults() { _periodicFaults = false; }

    int clientCount() const { return static_cast<int>(_clients.size()); }
    std::uint64_t tuplesSent() const { return _tuplesSent; }
    std::uint64_t malformedTuplesSent() const { return _malformedSent; }
    std::uint64_t connectionsAccepted() const { return _accepted; }
    double now_s() const { return static_cast<double>(_clock.nsecsElapsed()) * 1e-9; }

    /// The tuple text of one reading: quantised as the sensor's frames (0.01 N, 0.001 N m) and
    /// clipped at the range.
    static QByteArray tupleText(const std::array<double, 6>& wrench_N_Nm,
                                const snapid::protocol::Ft300Range& range = {});

signals:
    void clientConnected();
    void clientDisconnected();

private:
    struct Client {
        QTcpSocket* socket = nullptr;
        double connected_s = 0.0;
        std::uint64_t tuples = 0;
        bool stallLogged = false;
        bool saturationLogged = false;
    };

    void _accept();
    void _tick();
    void _send(QTcpSocket* socket, QByteArray text);
    QByteArray _garbage(int bytes);

    Ft300TcpEmulatorSettings _settings;
    Ft300ReadingSource _source;
    QTcpServer* _server = nullptr;
    std::list<Client> _clients;
    QTimer _timer;
    QElapsedTimer _clock;
    FramePacer _pacer;
    std::mt19937 _noise;
    QString _error;
    snapid::protocol::Ft300Range _range;
    bool _manualStall = false;
    bool _saturated = false;
    bool _periodicFaults = true;
    int _corruptLeft = 0;
    std::uint64_t _tuplesSent = 0;
    std::uint64_t _malformedSent = 0;
    std::uint64_t _accepted = 0;
};

} // namespace snapid::emulators
