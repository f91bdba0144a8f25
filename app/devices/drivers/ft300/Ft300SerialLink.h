// SPDX-License-Identifier: Apache-2.0
// The FT300 serial session on the I/O thread: Modbus RTU set-up, then the binary stream.
#pragma once

#include "protocol/ft300/Ft300Modbus.h"
#include "protocol/ft300/Ft300StreamParser.h"
#include "drivers/ft300/Ft300DeviceInfo.h"
#include "drivers/ft300/Ft300SerialSettings.h"
#include "drivers/ft300/BadFrameRate.h"
#include "drivers/ft300/SampleFanout.h"
#include "drivers/ft300/SensorLinkState.h"

#include <QObject>
#include <QSerialPort>

#include <functional>
#include <mutex>

class QModbusReply;
class QModbusRtuSerialClient;
class QTimer;

namespace snapid::ft300 {

class StallWatch;

/// Runs on the Ft300SerialSensor's I/O thread; only its slots are called from elsewhere (queued).
/// The status getters are thread-safe. See Ft300SerialLink.cpp for the connection sequence.
class Ft300SerialLink : public QObject {
    Q_OBJECT
public:
    Ft300SerialLink(const Ft300SerialSettings& settings, SampleFanout& fanout);

    SensorLinkState state() const;
    QString lastError() const;
    Ft300DeviceInfo deviceInfo() const;
    snapid::protocol::Ft300StreamCounters counters() const;

public slots:
    /// Connect, read the device, start and read the stream (`stream` false: stop after the
    /// device info, the port released).
    void start(bool stream);
    /// Jam the stream and release the port.
    void stop();
    /// Best effort on destruction: one jam, written synchronously, then close.
    void shutdown();

signals:
    void stateChanged(snapid::ft300::SensorLinkState state);
    void deviceInfoRead(const snapid::ft300::Ft300DeviceInfo& info);
    void errorOccurred(const QString& userText);
    void streamStalled(double silence_s);
    void streamResumed();
    void crcErrorsChanged(quint64 total);

private:
    enum class Step { Idle, Listening, Jamming, Modbus, Streaming };

    void _setState(SensorLinkState state);
    void _fail(const QString& what);
    QString _prefix() const;
    bool _openRawPort();
    QString _portOpenError() const;
    void _releaseAll();

    void _listenForStream();
    void _jam(std::function<void()> whenQuiet);
    void _onJamBytes();
    void _beginModbus();
    void _modbusRequest(const snapid::protocol::ModbusRequest& request,
                        std::function<void(const snapid::protocol::ModbusReply&)> onOk);
    void _readSerialNumber();
    void _readProductionYear();
    void _startStream();
    void _openStream();
    void _onStreamBytes();
    void _onPortError(QSerialPort::SerialPortError error);
    void _onStalled(double silence_s);

    Ft300SerialSettings _settings;
    SampleFanout& _fanout;
    QSerialPort* _port;
    QModbusRtuSerialClient* _modbus = nullptr;
    QTimer* _phaseTimer; ///< listening window, jam quiet window
    StallWatch* _stall;
    snapid::protocol::Ft300StreamParser _parser;
    Step _step = Step::Idle;
    bool _streamWanted = true;
    bool _bytesWhileListening = false;
    std::function<void()> _afterJam;
    double _lastJam_s = 0.0;
    int _jamsSent = 0;
    double _lastSample_s = 0.0;
    BadFrameRate _badFrames;
    Ft300DeviceInfo _pendingInfo;

    mutable std::mutex _statusMutex;
    SensorLinkState _state = SensorLinkState::Disconnected;
    QString _lastError;
    Ft300DeviceInfo _info;
    snapid::protocol::Ft300StreamCounters _counters;
};

} // namespace snapid::ft300
