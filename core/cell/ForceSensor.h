// SPDX-License-Identifier: Apache-2.0
// The wrist force/torque sensor as the procedures use it: a device-neutral interface implemented
// by the virtual cell now and by the FT300 driver later.
#pragma once

#include "protocol/SensorSample.h"

#include <functional>
#include <string>

namespace snapid::cell {

/// A 6-axis F/T sensor streaming samples (the FT300: 100 Hz). Samples are delivered to every
/// subscriber on the thread that runs the device (for the virtual cell: the thread making the
/// arm's blocking calls); a callback must not subscribe or unsubscribe.
class ForceSensor {
public:
    using SampleCallback = std::function<void(const protocol::SensorSample&)>;
    using Subscription = int;

    virtual ~ForceSensor() = default;

    /// Software zero on the current reading: later samples are relative to it.
    virtual void zero() = 0;
    /// Adds a receiver of every sample; returns its handle for unsubscribe().
    virtual Subscription subscribe(SampleCallback callback) = 0;
    virtual void unsubscribe(Subscription subscription) = 0;
    /// The current time on the clock of SensorSample::t_s (s).
    virtual double now_s() const = 0;
    /// The last sample received.
    virtual protocol::SensorSample lastSample() const = 0;
    /// How old the last sample is now (s), read consistently: the sample first, then the clock
    /// (a sensor whose clock can restart, as the virtual cell's at a new part, reads both at once).
    virtual double sampleAge_s() const {
        const double t = lastSample().t_s;
        return now_s() - t;
    }
    /// Names the device in a safety stop, e.g. "FT300 via URCap at 10.0.0.2:63351".
    virtual std::string name() const { return "the force sensor"; }
};

} // namespace snapid::cell
