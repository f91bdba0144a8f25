// SPDX-License-Identifier: Apache-2.0
// The ForceSensor side every real driver shares: subscribers, software zero, the last sample.
#pragma once

#include "cell/ForceSensor.h"
#include "cell/SafetyStopCause.h"

#include <array>
#include <map>
#include <mutex>

namespace snapid::ft300 {

/// Thread-safe. publish() runs on the driver's I/O thread and calls the subscribers there, with
/// the subscriber lock held: once unsubscribe() has returned, its callback is not running and
/// will not be called again. So a callback must not subscribe or unsubscribe (ForceSensor's rule);
/// it may call zero() and lastSample().
class SampleFanout {
public:
    using Callback = snapid::cell::ForceSensor::SampleCallback;
    using Subscription = snapid::cell::ForceSensor::Subscription;

    Subscription subscribe(Callback callback);
    void unsubscribe(Subscription subscription);

    /// Software tare: later samples are relative to the current raw reading (or to the next one
    /// when none has arrived yet).
    void zero();
    /// Drops the tare (raw readings again).
    void clearZero();

    /// Tares `raw`, stores it as the last sample, hands it to every subscriber.
    void publish(const snapid::protocol::SensorSample& raw);
    /// The last sample after the tare; t_s = 0 and a zero wrench before the first.
    snapid::protocol::SensorSample lastSample() const;
    bool hasSample() const;

    /// Who hears the link's faults (stall, drop, bad frames); called on the I/O thread.
    void setFaultHandler(snapid::cell::FaultHandler handler);
    void reportFault(snapid::cell::SafetyStopCause cause, const std::string& text);

private:
    mutable std::mutex _stateMutex;
    snapid::protocol::SensorSample _lastRaw;
    std::array<double, 6> _offset{};
    bool _hasSample = false;
    bool _zeroPending = false;

    std::mutex _handlerMutex;
    snapid::cell::FaultHandler _faultHandler;

    std::mutex _subscriberMutex;
    std::map<Subscription, Callback> _subscribers;
    Subscription _nextSubscription = 1;
};

} // namespace snapid::ft300
