// SPDX-License-Identifier: Apache-2.0
// The FT300 on a UR tool flange, read through the Robotiq URCap's TCP stream, as a ForceSensor.
#pragma once

#include "cell/ForceSensor.h"
#include "protocol/ft300/UrcapStreamParser.h"
#include "drivers/ft300/SampleFanout.h"
#include "drivers/ft300/SensorLinkState.h"
#include "drivers/ft300/UrcapStreamSettings.h"

#include <QObject>
#include <QThread>

namespace snapid::ft300 {

class UrcapStreamLink;

/// Construct from settings, call start(), wait for stateChanged(Streaming). The TCP client runs
/// on a thread this object owns; same thread rules as Ft300SerialSensor: samples reach
/// subscribers on the I/O thread, signals arrive on this object's thread, stamps are
/// steadyClockNow_s() at decode. A lost connection is reported (errorOccurred) and retried
/// after reconnectDelay_ms until stop(), unless the settings say otherwise (then Failed).
/// The URCap's own zero (SET ZRO on port 63350) is not used: zero() is a software tare here.
class UrcapStreamSensor : public QObject, public snapid::cell::ForceSensor {
    Q_OBJECT
public:
    explicit UrcapStreamSensor(const UrcapStreamSettings& settings, QObject* parent = nullptr);
    ~UrcapStreamSensor() override;

    const UrcapStreamSettings& settings() const { return _settings; }

    void start(); ///< asynchronous
    void stop();  ///< asynchronous; ends in stateChanged(Disconnected)

    SensorLinkState state() const;
    QString lastError() const;
    /// Tuples, malformed tuples and garbage bytes of the current connection.
    snapid::protocol::UrcapStreamCounters streamCounters() const;
    /// Connections established since construction (reconnects included).
    int connectionsMade() const;

    // ForceSensor
    void zero() override { _fanout.zero(); }
    Subscription subscribe(SampleCallback callback) override {
        return _fanout.subscribe(std::move(callback));
    }
    void unsubscribe(Subscription subscription) override { _fanout.unsubscribe(subscription); }
    double now_s() const override;
    snapid::protocol::SensorSample lastSample() const override { return _fanout.lastSample(); }
    std::string name() const override {
        return "FT300 via URCap at " + _settings.host.toStdString() + ":" + std::to_string(_settings.port);
    }

    /// Hears a stalled stream, a lost connection and too many malformed tuples, on the I/O thread
    /// at once (SafeRobotArm::reportFault): the signals below reach this object's thread only
    /// when its event loop runs.
    void setFaultHandler(snapid::cell::FaultHandler handler) { _fanout.setFaultHandler(std::move(handler)); }

signals:
    void stateChanged(snapid::ft300::SensorLinkState state);
    /// One line for the user, e.g. "FT300 via URCap at 10.0.0.2:63351: connection refused (...)".
    void errorOccurred(const QString& userText);
    void streamStalled(double silence_s);
    void streamResumed();
    void malformedTuplesChanged(quint64 total);

private:
    UrcapStreamSettings _settings;
    SampleFanout _fanout;
    QThread _thread;
    UrcapStreamLink* _link;
};

} // namespace snapid::ft300
