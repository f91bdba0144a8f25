// SPDX-License-Identifier: Apache-2.0
// Calibrated state probabilities of one tree (method.md, section 14): each tree gives a
// distribution over its states (the product of the Platt probabilities along each root-to-leaf
// path), tempered and mixed with a uniform floor, both fitted on out-of-fold paths.
#pragma once

#include <array>
#include <vector>

namespace snapid {

/// [s - 1]: P(state s) for the states 1..9 (kStateCount, State.h); 0 off the tree.
using StateDistribution = std::array<double, 9>;

struct TreeCalibration {
    double temperature = 1.0; ///< log-probabilities are divided by it (> 1 softens, < 1 sharpens)
    double floor = 0.0;       ///< weight of the uniform distribution over the tree's states mixed in
};

/// The calibrated distribution over `states` (the tree's leaves): raw^(1/T), renormalised, then
/// (1 - floor) of it plus floor spread evenly over the states.
StateDistribution calibrated(const StateDistribution& raw, const std::vector<int>& states,
                             const TreeCalibration& calibration);

/// One bin of a reliability diagram: trials whose decided state had a probability in [from, to).
struct ReliabilityBin {
    double from = 0.0;
    double to = 0.0;
    int count = 0;
    double meanPredicted = 0.0; ///< mean probability of the decided state
    double observed = 0.0;      ///< fraction of them decided right
};

struct Reliability {
    int trials = 0;
    double brier = 0.0;   ///< mean over trials of sum_s (P(s) - [s is the truth])^2, 0..2
    double logLoss = 0.0; ///< mean of -ln P(truth), P clamped at 1e-12
    std::vector<ReliabilityBin> bins;
};

/// Reliability of distributions against the true states, `binCount` equal bins over [0, 1].
Reliability reliabilityOf(const std::vector<StateDistribution>& predicted, const std::vector<int>& truth,
                          int binCount = 5);

/// What calibrating a tree did: the parameters and the out-of-fold reliability before and after.
struct TreeCalibrationRecord {
    TreeCalibration parameters;
    int folds = 0;
    Reliability before; ///< the raw products of Platt probabilities
    Reliability after;  ///< with `parameters` applied
};

/// The temperature and floor minimising the log loss of the out-of-fold `raw` distributions
/// against `truth` (a fixed grid: deterministic; ties keep the smaller change from raw).
TreeCalibration fitTreeCalibration(const std::vector<StateDistribution>& raw, const std::vector<int>& truth,
                                   const std::vector<int>& states);

/// Fits and records the calibration of one tree from its out-of-fold distributions.
TreeCalibrationRecord calibrateTree(const std::vector<StateDistribution>& raw, const std::vector<int>& truth,
                                    const std::vector<int>& states, int folds);

} // namespace snapid
