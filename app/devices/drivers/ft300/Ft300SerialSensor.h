// SPDX-License-Identifier: Apache-2.0
// The real Robotiq FT300 on a serial line (Modbus RTU set-up, 100 Hz binary stream), as a
// ForceSensor.
#pragma once

#include "cell/ForceSensor.h"
#include "protocol/ft300/Ft300StreamParser.h"
#include "drivers/ft300/Ft300DeviceInfo.h"
#include "drivers/ft300/Ft300SerialSettings.h"
#include "drivers/ft300/SampleFanout.h"
#include "drivers/ft300/SensorLinkState.h"

#include <QObject>
#include <QThread>

namespace snapid::ft300 {

class Ft300SerialLink;

/// Construct from settings, call start(), wait for stateChanged(Streaming) (or deviceInfoRead,
/// errorOccurred). All serial I/O runs on a thread this object owns, with its own event loop.
///
/// Threads: the control functions and getters may be called from any thread and never block
/// (except the destructor, which sends the jam and waits for the I/O thread to end). Samples go
/// to subscribers on the I/O thread (as ForceSensor allows): a callback must be quick and must
/// not subscribe or unsubscribe. Signals are delivered on the thread this object lives on.
/// Timestamps: steadyClockNow_s() at frame decode, the clock now_s() reports.
class Ft300SerialSensor : public QObject, public snapid::cell::ForceSensor {
    Q_OBJECT
public:
    explicit Ft300SerialSensor(const Ft300SerialSettings& settings, QObject* parent = nullptr);
    ~Ft300SerialSensor() override;

    const Ft300SerialSettings& settings() const { return _settings; }

    /// Connects, reads the device info, starts and reads the stream (asynchronous).
    void start();
    /// Reads the device info only and releases the port (asynchronous; deviceInfoRead, then
    /// stateChanged(Disconnected)). For `snapid devices`.
    void readDeviceInfo();
    /// Stops the stream with the jam sequence and releases the port (asynchronous; ends in
    /// stateChanged(Disconnected)). Modbus answers again afterwards; start() may follow.
    void stop();

    SensorLinkState state() const;
    /// The last error as one line for the user (empty when none since start()).
    QString lastError() const;
    /// Valid after deviceInfoRead.
    Ft300DeviceInfo deviceInfo() const;
    /// Frames, CRC errors, resyncs and garbage bytes of the current stream.
    snapid::protocol::Ft300StreamCounters streamCounters() const;

    // ForceSensor
    void zero() override { _fanout.zero(); }
    Subscription subscribe(SampleCallback callback) override {
        return _fanout.subscribe(std::move(callback));
    }
    void unsubscribe(Subscription subscription) override { _fanout.unsubscribe(subscription); }
    double now_s() const override;
    snapid::protocol::SensorSample lastSample() const override { return _fanout.lastSample(); }
    std::string name() const override { return "FT300 on " + _settings.portName.toStdString(); }

    /// Hears a stalled stream, a lost port and too many CRC errors, on the I/O thread at once
    /// (SafeRobotArm::reportFault): the signals below reach this object's thread only when its
    /// event loop runs.
    void setFaultHandler(snapid::cell::FaultHandler handler) { _fanout.setFaultHandler(std::move(handler)); }

signals:
    void stateChanged(snapid::ft300::SensorLinkState state);
    void deviceInfoRead(const snapid::ft300::Ft300DeviceInfo& info);
    /// One line for the user, e.g. "FT300 on /dev/ttyUSB0: no reply from slave 9 (...)".
    void errorOccurred(const QString& userText);
    /// No frame for longer than the stall timeout (50 ms by default); silence so far.
    void streamStalled(double silence_s);
    void streamResumed();
    /// The stream's CRC error count changed (total since the stream started).
    void crcErrorsChanged(quint64 total);

private:
    Ft300SerialSettings _settings;
    SampleFanout _fanout;
    QThread _thread;
    Ft300SerialLink* _link;
};

} // namespace snapid::ft300
