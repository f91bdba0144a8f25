// SPDX-License-Identifier: Apache-2.0
// Seeded random numbers that are identical on every standard library (mt19937_64 + Box-Muller).
#pragma once

#include <cstdint>
#include <random>

namespace snapid::cell {

/// std::mt19937_64 is specified bit for bit by the standard; std::normal_distribution is not.
/// This draws uniforms and normals from the raw engine output so results match everywhere.
class GaussianSource {
public:
    explicit GaussianSource(std::uint64_t seed = 0) : _engine(seed) {}

    void reseed(std::uint64_t seed);
    /// Uniform in [0, 1), 53 random bits.
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal (Box-Muller, the second value of each pair is kept for the next call).
    double normal();
    double normal(double mean, double sigma) { return mean + sigma * normal(); }
    /// A new 64-bit value, e.g. to seed a sub-stream.
    std::uint64_t next() { return _engine(); }

private:
    std::mt19937_64 _engine;
    double _spare = 0.0;
    bool _hasSpare = false;
};

/// SplitMix64 mix of a seed and a stream index: independent, reproducible seeds per trial/stream.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

} // namespace snapid::cell
