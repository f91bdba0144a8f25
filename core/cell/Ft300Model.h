// SPDX-License-Identifier: Apache-2.0
// The Robotiq FT300 as the identification sees it: 100 Hz, int16 quantisation, noise, bias,
// drift, timestamp jitter, saturation, software zeroing.
#pragma once

#include "cell/GaussianSource.h"
#include "protocol/SensorSample.h"

#include <array>
#include <cstdint>

namespace snapid::cell {

/// Defaults: noise an estimate (docs/virtual-cell.md, FT300 model), quantisation the stream's int16
/// scaling (docs/protocols.md §6.4), and
/// docs/protocols.md §6.7 (range, rate).
struct Ft300Settings {
    double rate_Hz = 100.0;
    double forceResolution_N = 0.01;     ///< stream frames carry N x 100
    double torqueResolution_Nm = 0.001;  ///< and N m x 1000
    double forceNoise_N = 0.1;           ///< white noise sigma, Fx Fy Fz
    double torqueNoiseXY_Nm = 0.005;     ///< Tx Ty
    double torqueNoiseZ_Nm = 0.003;      ///< Tz
    double biasForce_N = 5.0;            ///< sigma of the per-trial raw offset (removed by zeroing)
    double biasTorque_Nm = 0.1;
    double driftForce_N_per_s = 0.02;    ///< sigma of the per-trial drift rate (not removed)
    double driftTorque_Nm_per_s = 0.0005;
    double timestampJitter_s = 0.001;    ///< uniform +- jitter of the reported time
    double forceRange_N = 300.0;         ///< raw readings clip here
    double torqueRange_Nm = 30.0;
};

class Ft300Model {
public:
    explicit Ft300Model(const Ft300Settings& settings = {});

    const Ft300Settings& settings() const { return _settings; }
    double samplePeriod_s() const { return 1.0 / _settings.rate_Hz; }

    /// Starts a trial: reseeds the noise, draws this trial's bias and drift rate, clears the zero.
    /// Drift is measured from `t0_s`.
    void newTrial(std::uint64_t seed, double t0_s);

    /// Reading of `trueWrench` (N, N m) sampled at `t_s` (the sensor clock, exact).
    protocol::SensorSample read(const std::array<double, 6>& trueWrench, double t_s);

    /// Software zero (as the drivers' SET ZRO): later readings subtract the last raw reading.
    void zero() { _offset = _lastRaw; }

    /// The raw (not zeroed) value of a channel with no load at time t: bias + drift.
    double rawOffset(int channel, double t_s) const;

private:
    Ft300Settings _settings;
    GaussianSource _random;
    std::array<double, 6> _bias{};
    std::array<double, 6> _drift{};
    std::array<double, 6> _offset{};
    std::array<double, 6> _lastRaw{};
    double _t0 = 0.0;
};

} // namespace snapid::cell
