// SPDX-License-Identifier: Apache-2.0
// Records the phases of a trial from a ForceSensor's samples (architecture.md: ForceSensor ->
// TrialRecorder -> Profile), with the peak Fz since the last zero.
#pragma once

#include "cell/ForceSensor.h"
#include "method/Profile.h"

#include <mutex>

namespace snapid::cell {

/// Subscribes to `sensor` for its lifetime. Between start(t0) and stop() it keeps the samples
/// stamped at or after t0, with times relative to t0 and strictly increasing (a jittered stamp
/// that does not advance is dropped). Samples may arrive on the sensor's own thread (a real
/// driver's I/O thread) while the procedure calls start()/stop() on its worker: a mutex guards both.
class TrialRecorder {
public:
    explicit TrialRecorder(ForceSensor& sensor);
    ~TrialRecorder();
    TrialRecorder(const TrialRecorder&) = delete;
    TrialRecorder& operator=(const TrialRecorder&) = delete;

    /// Starts a phase at `t0_s` (the sensor's clock, ForceSensor::now_s()).
    void start(double t0_s);
    /// Ends the phase and returns its profile.
    snapid::Profile stop();
    bool recording() const;

    /// Largest Fz of any sample since resetPeak().
    double peakFz_N() const;
    void resetPeak();

private:
    void take(const protocol::SensorSample& s);

    mutable std::mutex _mutex;
    ForceSensor& _sensor;
    ForceSensor::Subscription _subscription = 0;
    snapid::Profile _profile;
    double _t0 = 0.0;
    bool _active = false;
    double _peakFz = 0.0;
};

} // namespace snapid::cell
