// SPDX-License-Identifier: Apache-2.0
// Seeded, platform-independent sample orderings and stratified folds.
#pragma once

#include <cstdint>
#include <vector>

namespace snapid {

/// Fisher-Yates permutation of 0..n-1 driven by std::mt19937_64(seed), with its own bounded
/// draw, so that the order is the same with every standard library.
std::vector<int> seededPermutation(int n, uint64_t seed);

/// Fold index (0..k-1) for each sample, stratified by `classes`: the samples of each class are
/// shuffled with `seed` and dealt round-robin, continuing the deal from class to class, so every
/// fold holds about n/k samples and each class spreads evenly. k is clamped to [2, n].
std::vector<int> stratifiedFolds(const std::vector<int>& classes, int k, uint64_t seed);

} // namespace snapid
