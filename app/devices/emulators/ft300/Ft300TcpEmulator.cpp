// SPDX-License-Identifier: Apache-2.0
// The URCap stream emulator. The real server runs next to the sensor on the robot and writes each
// tuple with MSG_DONTWAIT; we write into the socket's buffer at the frame rate.
#include "emulators/ft300/Ft300TcpEmulator.h"

#include "method/NumberText.h"
#include "emulators/FaultClock.h"

#include <QDebug>

#include <QTcpServer>
#include <QTcpSocket>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snapid::emulators {

namespace {
constexpr double kForceStep_N = 0.01;
constexpr double kTorqueStep_Nm = 0.001;
} // namespace

Ft300TcpEmulator::Ft300TcpEmulator(const Ft300TcpEmulatorSettings& settings, QObject* parent)
    : QObject(parent), _settings(settings), _source(restingFt300Source(settings.seed)),
      _pacer(settings.rate_Hz), _noise(static_cast<std::mt19937::result_type>(settings.seed)) {
    _clock.start();
    _timer.setTimerType(Qt::PreciseTimer);
    _timer.setInterval(std::max(1, static_cast<int>(500.0 / settings.rate_Hz)));
    connect(&_timer, &QTimer::timeout, this, &Ft300TcpEmulator::_tick);
}

Ft300TcpEmulator::~Ft300TcpEmulator() {
    stop();
}

bool Ft300TcpEmulator::start() {
    stop();
    _server = new QTcpServer(this);
    _server->setMaxPendingConnections(1); // as the URCap's server: one client at a time queued
    if (!_server->listen(_settings.bindAddress, _settings.port)) {
        _error = tr("cannot listen on %1:%2: %3")
                     .arg(_settings.bindAddress.toString())
                     .arg(_settings.port)
                     .arg(_server->errorString());
        delete _server;
        _server = nullptr;
        return false;
    }
    connect(_server, &QTcpServer::newConnection, this, &Ft300TcpEmulator::_accept);
    _pacer.restart(now_s());
    _timer.start();
    _error.clear();
    return true;
}

void Ft300TcpEmulator::stop() {
    _timer.stop();
    dropClients();
    delete _server;
    _server = nullptr;
}

bool Ft300TcpEmulator::isListening() const {
    return _server && _server->isListening();
}

quint16 Ft300TcpEmulator::port() const {
    return _server ? _server->serverPort() : 0;
}

QString Ft300TcpEmulator::description() const {
    const bool loopback = _settings.bindAddress.isLoopback();
    return tr("FT300 URCap stream emulator listening on %1:%2 (%3)")
        .arg(_settings.bindAddress.toString())
        .arg(port())
        .arg(loopback ? tr("loopback only") : tr("reachable from other machines"));
}

void Ft300TcpEmulator::setSource(Ft300ReadingSource source) {
    _source = std::move(source);
}

void Ft300TcpEmulator::dropClients() {
    for (Client& client : _clients) {
        client.socket->disconnect(this);
        client.socket->abort();
        client.socket->deleteLater();
        emit clientDisconnected();
    }
    _clients.clear();
}

void Ft300TcpEmulator::_accept() {
    while (QTcpSocket* socket = _server->nextPendingConnection()) {
        _clients.push_back({socket, now_s(), 0});
        ++_accepted;
        connect(socket, &QTcpSocket::disconnected, this, [this, socket] {
            _clients.remove_if([socket](const Client& c) { return c.socket == socket; });
            socket->deleteLater();
            emit clientDisconnected();
        });
        emit clientConnected();
    }
}

QByteArray Ft300TcpEmulator::tupleText(const std::array<double, 6>& wrench,
                                       const snapid::protocol::Ft300Range& range) {
    double v[6];
    for (int c = 0; c < 6; ++c) {
        const bool force = c < 3;
        const double limit = force ? range.force_N : range.torque_Nm;
        const double step = force ? kForceStep_N : kTorqueStep_Nm;
        v[c] = std::round(std::clamp(wrench[c], -limit, limit) / step) * step;
    }
    // printf's "( %f , ... )" in the C locale, whatever the process's (a URCap client reads '.').
    std::string text = "(";
    for (int c = 0; c < 6; ++c) text += (c ? " , " : " ") + snapid::fixedNumberText(v[c], 6);
    text += " )";
    return QByteArray(text.data(), qsizetype(text.size()));
}

QByteArray Ft300TcpEmulator::_garbage(int bytes) {
    // Printable noise without '(' or ')', so it can neither open nor close a tuple.
    static const char alphabet[] = "abcdefghijklmnopqrstuvwxyz#*!?";
    std::uniform_int_distribution<int> pick(0, static_cast<int>(sizeof alphabet) - 2);
    QByteArray out;
    for (int i = 0; i < bytes; ++i)
        out.append(alphabet[pick(_noise)]);
    return out;
}

void Ft300TcpEmulator::_send(QTcpSocket* socket, QByteArray text) {
    if (_settings.faults.latency_ms <= 0) {
        socket->write(text);
        return;
    }
    QTimer::singleShot(_settings.faults.latency_ms, Qt::PreciseTimer, socket,
                       [socket, text] { socket->write(text); });
}

void Ft300TcpEmulator::_tick() {
    const double t_s = now_s();
    const int frames = _pacer.due(t_s);
    const Ft300EmulatorFaults& faults = _settings.faults;
    for (int i = 0; i < frames; ++i) {
        const auto wrench = _source(t_s).wrench;
        auto full = wrench;
        for (int c = 0; c < 6; ++c)
            full[c] = std::copysign(c < 3 ? _range.force_N : _range.torque_Nm, wrench[c]);
        const QByteArray tuple = tupleText(wrench, _range);
        const QByteArray saturatedTuple = tupleText(full, _range);
        for (auto it = _clients.begin(); it != _clients.end();) {
            Client& client = *it++;
            const double age_s = t_s - client.connected_s;
            if (faults.dropAfter_s > 0.0 && age_s >= faults.dropAfter_s) {
                qWarning().noquote() << "injected fault: FT300 URCap stream dropped" << monotonicStamp();
                QTcpSocket* socket = client.socket;
                socket->disconnect(this);
                socket->abort();
                socket->deleteLater();
                _clients.remove_if([socket](const Client& c) { return c.socket == socket; });
                emit clientDisconnected();
                continue;
            }
            const bool timedStall =
                faults.stallAfter_s > 0.0 && age_s >= faults.stallAfter_s &&
                (faults.stallFor_s <= 0.0 || age_s < faults.stallAfter_s + faults.stallFor_s);
            if (timedStall && !client.stallLogged) {
                client.stallLogged = true;
                qWarning().noquote() << "injected fault: FT300 URCap stream stalled" << monotonicStamp();
            }
            if (_manualStall || timedStall)
                continue;
            const bool faultsDue = age_s >= faults.faultsAfter_s;
            const bool faultsOn = _periodicFaults && faultsDue;
            const bool saturated = _saturated || (faults.saturated && faultsDue);
            if (saturated && faults.saturated && !client.saturationLogged) {
                client.saturationLogged = true;
                qWarning().noquote() << "injected fault: FT300 URCap stream saturated" << monotonicStamp();
            }
            const std::uint64_t index = client.tuples + 1;
            QByteArray text;
            if (faultsOn && faults.garbageEveryFrames > 0 && index % faults.garbageEveryFrames == 0) {
                qWarning().noquote() << "injected fault: FT300 URCap line noise" << monotonicStamp();
                text += _garbage(faults.garbageLength_bytes);
            }
            bool corrupt = false;
            if (_corruptLeft > 0) {
                --_corruptLeft;
                corrupt = true;
            }
            if (faultsOn && faults.badCrcEveryFrames > 0 && index % faults.badCrcEveryFrames == 0) {
                qWarning().noquote() << "injected fault: FT300 URCap malformed tuple" << monotonicStamp();
                corrupt = true;
            }
            const QByteArray& reading = saturated ? saturatedTuple : tuple;
            if (corrupt) {
                QByteArray bad = reading;
                bad.replace(bad.indexOf(',') + 2, 1, "#"); // field 2 is no longer a number
                text += bad;
                ++_malformedSent;
            } else {
                text += reading;
                ++_tuplesSent;
            }
            ++client.tuples;
            _send(client.socket, text);
        }
    }
}

void Ft300TcpEmulator::setStalled(bool stalled) {
    // The onset on the monotonic clock, as for a timed stall: tests measure onset to stop.
    if (stalled && !_manualStall)
        qWarning().noquote() << "injected fault: FT300 URCap stream stalled" << monotonicStamp();
    _manualStall = stalled;
}

} // namespace snapid::emulators
