// SPDX-License-Identifier: Apache-2.0
// The live F/T plot's history: the last N seconds of sensor samples, on one continuous time axis.
#pragma once

#include "protocol/SensorSample.h"

#include <array>
#include <cstddef>
#include <deque>

namespace snapid::widgets {

/// Samples kept for `capacitySeconds` behind the newest one (older ones fall out), with a hard
/// cap on their count so a runaway source cannot exhaust memory. Sensor clocks that restart (the
/// virtual cell resets its clock at every trial) are joined: a sample older than the last one
/// continues the axis one sample period later, so the plot's time never runs backwards.
class SampleBuffer {
public:
    struct Entry {
        double t_s = 0.0;                 ///< on the plot's continuous axis
        std::array<float, 6> wrench{};    ///< Fx Fy Fz (N) Tx Ty Tz (N m)
    };

    explicit SampleBuffer(double capacitySeconds = 60.0, std::size_t maxSamples = 4'000'000);

    void setCapacitySeconds(double seconds);
    double capacitySeconds() const { return _capacity_s; }

    void append(const protocol::SensorSample& sample);
    void clear();

    bool empty() const { return _entries.empty(); }
    std::size_t size() const { return _entries.size(); }
    const Entry& at(std::size_t i) const { return _entries[i]; }
    double firstTime_s() const { return _entries.empty() ? 0.0 : _entries.front().t_s; }
    double lastTime_s() const { return _entries.empty() ? 0.0 : _entries.back().t_s; }
    /// The plot time that a sensor time stamp maps to now (after the joins so far).
    double plotTime_s(double sensorTime_s) const { return sensorTime_s + _offset_s; }
    /// Index of the first entry with t >= t_s (size() when none).
    std::size_t lowerBound(double t_s) const;

private:
    void trim();

    std::deque<Entry> _entries;
    double _capacity_s;
    std::size_t _maxSamples;
    double _offset_s = 0.0;     ///< added to sensor time stamps (clock restarts)
    double _lastSensor_s = 0.0; ///< last raw time stamp
    double _period_s = 0.01;    ///< last sample interval, used to join a restarted clock
};

} // namespace snapid::widgets
