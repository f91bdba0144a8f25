// SPDX-License-Identifier: Apache-2.0
// Synthetic labelled datasets for tests and benchmarks: profiles whose state information sits in
// known channels, so that the right answer is known by construction.
#pragma once

#include "method/Dataset.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace snapid::testing {

/// Amplitude of each channel's signal for a state (the signal is amplitude * shape(t)).
using Amplitudes = std::function<std::array<double, 6>(int state)>;

struct SyntheticSpec {
    std::vector<int> states{1, 2, 3, 4, 5, 6, 7, 8, 9};
    int trialsPerState = 15;
    double durationSeconds = 2.2;       ///< assembly phase length
    double probeDurationSeconds = 1.1;  ///< probing phases (when probing)
    bool probing = true;
    double rateHz = 100.0;
    double jitterSeconds = 0.001;       ///< +- uniform time-stamp jitter
    std::array<double, 6> noise{0.3, 0.3, 0.3, 0.01, 0.01, 0.01}; ///< per-sample sigma
    double amplitudeSpread = 0.25;      ///< per-trial relative amplitude variation
    std::array<double, 6> amplitudeJitter{0.8, 0.8, 1.5, 0.02, 0.03, 0.03}; ///< per-trial absolute sigma
    uint64_t seed = 7;
};

/// Paper-like amplitudes: Fz grows on failure, Fx/Ty follow the sign of dx, Tz/Fy the sign of
/// dtheta_z, with overlaps so that the task is neither trivial nor chance.
std::array<double, 6> paperLikeAmplitudes(int state);

/// A dataset with `trialsPerState` trials of each state; amplitudes for the assembly phase come
/// from `assembly`, for the probing phases from `probe` (+x) and its mirror in x (-x).
Dataset syntheticDataset(const SyntheticSpec& spec, const Amplitudes& assembly = paperLikeAmplitudes,
                         const Amplitudes& probe = paperLikeAmplitudes);

} // namespace snapid::testing
