// SPDX-License-Identifier: Apache-2.0
#include "cell/Ft300Model.h"

#include <algorithm>
#include <cmath>

namespace snapid::cell {

Ft300Model::Ft300Model(const Ft300Settings& settings) : _settings(settings) {}

void Ft300Model::newTrial(std::uint64_t seed, double t0_s) {
    _random.reseed(seed);
    _t0 = t0_s;
    for (int c = 0; c < 6; ++c) {
        const bool force = c < 3;
        _bias[c] = _random.normal(0.0, force ? _settings.biasForce_N : _settings.biasTorque_Nm);
        _drift[c] = _random.normal(0.0, force ? _settings.driftForce_N_per_s : _settings.driftTorque_Nm_per_s);
    }
    _offset.fill(0.0);
    _lastRaw.fill(0.0);
}

double Ft300Model::rawOffset(int c, double t_s) const { return _bias[c] + _drift[c] * (t_s - _t0); }

protocol::SensorSample Ft300Model::read(const std::array<double, 6>& trueWrench, double t_s) {
    protocol::SensorSample s;
    for (int c = 0; c < 6; ++c) {
        const bool force = c < 3;
        const double sigma = force ? _settings.forceNoise_N
                                   : (c < 5 ? _settings.torqueNoiseXY_Nm : _settings.torqueNoiseZ_Nm);
        const double range = force ? _settings.forceRange_N : _settings.torqueRange_Nm;
        const double step = force ? _settings.forceResolution_N : _settings.torqueResolution_Nm;
        double raw = trueWrench[c] + rawOffset(c, t_s) + _random.normal(0.0, sigma);
        if (std::abs(raw) >= range) {
            raw = std::copysign(range, raw);
            s.saturated = true;
        }
        // The stream carries integers (value x 100 or x 1000): the host sees multiples of `step`.
        raw = std::round(raw / step) * step;
        _lastRaw[c] = raw;
        // Subtracting two quantised values keeps the result on the grid; round away the float dust.
        s.wrench[c] = std::round((raw - _offset[c]) / step) * step;
    }
    s.t_s = t_s + _random.uniform(-_settings.timestampJitter_s, _settings.timestampJitter_s);
    return s;
}

} // namespace snapid::cell
