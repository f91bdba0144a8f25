// SPDX-License-Identifier: Apache-2.0
// The URCap stream (docs/protocols.md §6.9): tuples with no line ends, framed by '(' ... ')' in
// protocol::UrcapStreamParser. The server writes faster than the sensor's 100 Hz and repeats values,
// so the stall rule (no tuple for 50 ms) means the same as on the serial line: the sensor, the
// URCap or the network has stopped.
#include "drivers/ft300/UrcapStreamLink.h"

#include "drivers/ft300/StallWatch.h"
#include "drivers/ft300/SteadyClock.h"

#include <QTcpSocket>
#include <QTimer>

#include <algorithm>
#include <string_view>

namespace snapid::ft300 {

namespace {
constexpr double kMinStampStep_s = 1e-6;
}

UrcapStreamLink::UrcapStreamLink(const UrcapStreamSettings& settings, SampleFanout& fanout)
    : _settings(settings), _fanout(fanout), _socket(new QTcpSocket(this)),
      _connectTimer(new QTimer(this)), _reconnectTimer(new QTimer(this)),
      _stall(new StallWatch(settings.stallTimeout_ms / 1000.0, this)), _parser(settings.range) {
    _connectTimer->setSingleShot(true);
    _reconnectTimer->setSingleShot(true);
    connect(_connectTimer, &QTimer::timeout, this, [this] {
        _lost(tr("no answer within %1 ms (check the robot's address and the network)")
                  .arg(_settings.connectTimeout_ms));
    });
    connect(_reconnectTimer, &QTimer::timeout, this, &UrcapStreamLink::_connect);
    connect(_socket, &QTcpSocket::connected, this, &UrcapStreamLink::_onConnected);
    connect(_socket, &QTcpSocket::readyRead, this, &UrcapStreamLink::_onBytes);
    connect(_socket, &QTcpSocket::errorOccurred, this, &UrcapStreamLink::_onSocketError);
    connect(_socket, &QTcpSocket::disconnected, this,
            [this] { _lost(tr("connection closed by the robot")); });
    connect(_stall, &StallWatch::stalled, this, &UrcapStreamLink::_onStalled);
}

SensorLinkState UrcapStreamLink::state() const {
    std::lock_guard lock(_statusMutex);
    return _state;
}

QString UrcapStreamLink::lastError() const {
    std::lock_guard lock(_statusMutex);
    return _lastError;
}

snapid::protocol::UrcapStreamCounters UrcapStreamLink::counters() const {
    std::lock_guard lock(_statusMutex);
    return _counters;
}

int UrcapStreamLink::connectionsMade() const {
    std::lock_guard lock(_statusMutex);
    return _connections;
}

void UrcapStreamLink::_setState(SensorLinkState state) {
    {
        std::lock_guard lock(_statusMutex);
        if (_state == state)
            return;
        _state = state;
    }
    emit stateChanged(state);
}

void UrcapStreamLink::_setError(const QString& text) {
    {
        std::lock_guard lock(_statusMutex);
        _lastError = text;
    }
    emit errorOccurred(text);
}

QString UrcapStreamLink::_prefix() const {
    return tr("FT300 via URCap at %1:%2: ").arg(_settings.host).arg(_settings.port);
}

void UrcapStreamLink::start() {
    if (_wanted)
        return;
    _wanted = true;
    {
        std::lock_guard lock(_statusMutex);
        _lastError.clear();
    }
    if (_settings.host.isEmpty()) {
        _wanted = false;
        _setState(SensorLinkState::Failed);
        _setError(_prefix() + tr("no robot host set"));
        return;
    }
    _connect();
}

void UrcapStreamLink::stop() {
    _wanted = false;
    _connectTimer->stop();
    _reconnectTimer->stop();
    _stall->stop();
    _socket->abort();
    _setState(SensorLinkState::Disconnected);
}

void UrcapStreamLink::_connect() {
    if (!_wanted)
        return;
    _setState(SensorLinkState::Connecting);
    _parser.reset();
    _socket->abort();
    _socket->connectToHost(_settings.host, _settings.port);
    _connectTimer->start(_settings.connectTimeout_ms);
}

void UrcapStreamLink::_onConnected() {
    _connectTimer->stop();
    _socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);
    {
        std::lock_guard lock(_statusMutex);
        ++_connections;
    }
    _stall->start(steadyClockNow_s());
    _badFrames.reset(_badEvents);
}

void UrcapStreamLink::_onBytes() {
    const QByteArray bytes = _socket->readAll();
    const double now = steadyClockNow_s();
    auto samples = _parser.feed(
        std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), now);
    // Stamped at decode; tuples of one read get increasing stamps a microsecond apart.
    for (auto& sample : samples) {
        sample.t_s = std::max(now, _lastSample_s + kMinStampStep_s);
        _lastSample_s = sample.t_s;
        _fanout.publish(sample);
    }
    quint64 malformedBefore = 0;
    quint64 malformedNow = 0;
    quint64 garbageBefore = 0;
    quint64 garbageNow = 0;
    {
        std::lock_guard lock(_statusMutex);
        malformedBefore = _counters.malformed;
        garbageBefore = _counters.garbageBytes;
        _counters = _parser.counters();
        malformedNow = _counters.malformed;
        garbageNow = _counters.garbageBytes;
    }
    if (malformedNow != malformedBefore)
        emit malformedTuplesChanged(malformedNow);
    // A read with line noise counts as one bad frame, as a malformed tuple does.
    _badEvents += (malformedNow - malformedBefore) + (garbageNow != garbageBefore ? 1 : 0);
    if (_badEvents != 0 && _badFrames.exceeded(_badEvents, now))
        _fanout.reportFault(snapid::cell::SafetyStopCause::SensorBadFrames,
                            (_prefix() + tr("%1 malformed tuples or bursts of line noise in one second (at most %2 are tolerated)")
                                             .arg(_badFrames.lastSecond())
                                             .arg(BadFrameRate::kMaxPerSecond))
                                .toStdString());
    if (samples.empty())
        return;
    _stall->frameReceived(now);
    const SensorLinkState was = state();
    if (was == SensorLinkState::Connecting || was == SensorLinkState::Stalled) {
        _setState(SensorLinkState::Streaming);
        if (was == SensorLinkState::Stalled)
            emit streamResumed();
    }
}

void UrcapStreamLink::_onSocketError(QAbstractSocket::SocketError error) {
    switch (error) {
    case QAbstractSocket::RemoteHostClosedError:
        return; // disconnected() follows and reports it
    case QAbstractSocket::ConnectionRefusedError:
        _lost(tr("connection refused (is the Robotiq URCap installed and the sensor running?)"));
        return;
    case QAbstractSocket::HostNotFoundError:
        _lost(tr("host not found (check the robot's address)"));
        return;
    default:
        _lost(_socket->errorString());
    }
}

void UrcapStreamLink::_lost(const QString& what) {
    if (!_wanted || _reconnectTimer->isActive())
        return; // stopped on purpose, or this loss is already being handled
    _connectTimer->stop();
    _stall->stop();
    if (_settings.reconnect) {
        _reconnectTimer->start(_settings.reconnectDelay_ms);
        _setState(SensorLinkState::Connecting);
        _setError(_prefix() + what +
                  tr("; reconnecting in %1 ms").arg(_settings.reconnectDelay_ms));
        _fanout.reportFault(snapid::cell::SafetyStopCause::SensorDropped, lastError().toStdString());
    } else {
        _wanted = false;
        _setState(SensorLinkState::Failed);
        _setError(_prefix() + what);
        _fanout.reportFault(snapid::cell::SafetyStopCause::SensorDropped, lastError().toStdString());
    }
    _socket->abort(); // may emit disconnected(): the guard above ignores it
}

void UrcapStreamLink::_onStalled(double silence_s) {
    // The error text first: a receiver of streamStalled on another thread reads lastError().
    _setError(_prefix() + tr("stream stalled: no data for %1 ms (check the sensor cable on the "
                             "tool flange and the URCap)")
                              .arg(qRound(silence_s * 1000.0)));
    _setState(SensorLinkState::Stalled);
    _fanout.reportFault(snapid::cell::SafetyStopCause::SensorStalled, lastError().toStdString());
    emit streamStalled(silence_s);
}

} // namespace snapid::ft300
