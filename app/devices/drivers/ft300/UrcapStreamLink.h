// SPDX-License-Identifier: Apache-2.0
// The URCap TCP stream session on the I/O thread: connect, parse, detect stalls, reconnect.
#pragma once

#include "protocol/ft300/UrcapStreamParser.h"
#include "drivers/ft300/BadFrameRate.h"
#include "drivers/ft300/SampleFanout.h"
#include "drivers/ft300/SensorLinkState.h"
#include "drivers/ft300/UrcapStreamSettings.h"

#include <QAbstractSocket>
#include <QObject>

#include <mutex>

class QTcpSocket;
class QTimer;

namespace snapid::ft300 {

class StallWatch;

/// Runs on the UrcapStreamSensor's I/O thread; its slots are called queued. Getters thread-safe.
class UrcapStreamLink : public QObject {
    Q_OBJECT
public:
    UrcapStreamLink(const UrcapStreamSettings& settings, SampleFanout& fanout);

    SensorLinkState state() const;
    QString lastError() const;
    snapid::protocol::UrcapStreamCounters counters() const;
    int connectionsMade() const;

public slots:
    void start();
    void stop();

signals:
    void stateChanged(snapid::ft300::SensorLinkState state);
    void errorOccurred(const QString& userText);
    void streamStalled(double silence_s);
    void streamResumed();
    void malformedTuplesChanged(quint64 total);

private:
    void _connect();
    void _onConnected();
    void _onBytes();
    void _onSocketError(QAbstractSocket::SocketError error);
    void _lost(const QString& what);
    void _onStalled(double silence_s);
    void _setState(SensorLinkState state);
    void _setError(const QString& text);
    QString _prefix() const;

    UrcapStreamSettings _settings;
    SampleFanout& _fanout;
    QTcpSocket* _socket;
    QTimer* _connectTimer;
    QTimer* _reconnectTimer;
    StallWatch* _stall;
    snapid::protocol::UrcapStreamParser _parser;
    bool _wanted = false;
    double _lastSample_s = 0.0;
    BadFrameRate _badFrames;
    quint64 _badEvents = 0;

    mutable std::mutex _statusMutex;
    SensorLinkState _state = SensorLinkState::Disconnected;
    QString _lastError;
    snapid::protocol::UrcapStreamCounters _counters;
    int _connections = 0;
};

} // namespace snapid::ft300
