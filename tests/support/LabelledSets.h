// SPDX-License-Identifier: Apache-2.0
// Synthetic labelled F/T sets of the shapes other cells and robots produce: any 2..9 of the nine
// states, short profiles (15-30 samples), no offsets, the assembly phase only. Deterministic by
// seed on every standard library. Two kinds, each with its right answer known by construction:
// a separable set (every state far from every other: held-out success near 100 %) and an
// amplitude ladder whose Bayes-optimal success rate is known in closed form.
#pragma once

#include "method/Dataset.h"
#include "method/TrainingSettings.h"

#include <cstdint>
#include <vector>

namespace snapid::testing {

struct LabelledSetShape {
    std::vector<int> states{2, 5, 7}; ///< distinct states in 1..9
    int trialsPerState = 20;
    int samples = 15;                 ///< samples per profile, at t = k / rateHz
    double rateHz = 50.0;
    uint64_t seed = 1;
};

/// Length of the shape's profiles: (samples - 1) / rate.
double shapeDurationSeconds(const LabelledSetShape& shape);

/// Training settings that fit the shape: t_span the whole profile, the grid the samples' own,
/// a B-spline basis no larger than the grid. Everything else is SnapID's default.
TrainingSettings settingsForShape(const LabelledSetShape& shape);

/// Every state has its own Fz level (8 standard deviations from the next) and its own sign
/// pattern in Fx, Fy and Tz: any two states are many standard deviations apart.
Dataset separableSet(const LabelledSetShape& shape);

/// States differ only in the amplitude of one fixed Fz bump; the amplitudes of the states (in the
/// order given) are equally spaced, `separation` standard deviations of the sufficient statistic
/// apart (per-trial amplitude noise and white sample noise together). The other five channels are
/// noise alone. Its Bayes-optimal success rate is ladderBayesRate(states, separation).
Dataset ladderSet(const LabelledSetShape& shape, double separation);

/// The Bayes-optimal decision for one profile of ladderSet(shape, separation): the state whose
/// amplitude is nearest the least-squares Fz amplitude of the profile on the bump.
int ladderBayesState(const LabelledSetShape& shape, double separation, const Profile& profile);

/// Bayes-optimal success rate (equal priors) of K classes on a line, neighbours `separation`
/// standard deviations apart: 1 - 2 (K - 1) / K * Q(separation / 2), Q the normal tail.
double ladderBayesRate(int classCount, double separation);

/// Replica R of write_labelled_sets' ladder-3 (and ladder_replicas.py's): states 1/3/8, 40 trials
/// each, 20 samples at 50 Hz, seed 21 + 1000 R, separation 2.5 (method.md 14.4's draws).
LabelledSetShape ladderReplicaShape(uint64_t replica);
inline constexpr double kLadderReplicaSeparation = 2.5;
Dataset ladderReplicaTrain(uint64_t replica);
/// The replica's held-out trials: 200 per state, seed + 1.
Dataset ladderReplicaValid(uint64_t replica);

} // namespace snapid::testing
