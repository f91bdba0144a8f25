// SPDX-License-Identifier: Apache-2.0
#include "cell/GaussianSource.h"

#include <cmath>
#include <numbers>

namespace snapid::cell {

void GaussianSource::reseed(std::uint64_t seed) {
    _engine.seed(seed);
    _hasSpare = false;
}

double GaussianSource::uniform() {
    return static_cast<double>(_engine() >> 11) * (1.0 / 9007199254740992.0); // 2^-53
}

double GaussianSource::normal() {
    if (_hasSpare) {
        _hasSpare = false;
        return _spare;
    }
    // Box-Muller on (0, 1]: 1 - uniform() never reaches 0, so the log is finite.
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    _spare = radius * std::sin(angle);
    _hasSpare = true;
    return radius * std::cos(angle);
}

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace snapid::cell
