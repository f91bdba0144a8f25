// SPDX-License-Identifier: Apache-2.0
// The paper's two campaigns as offset plans: the training grid with repeats and the validation set.
#pragma once

#include "cell/VirtualCellWorld.h"

#include <cstdint>
#include <string>
#include <vector>

namespace snapid::cell {

struct PlannedTrial {
    std::string id;
    PoseOffset offset;
    std::uint64_t seed = 0; ///< the trial's own seed (variation, noise)
};

/// method.md: the 9 x 9 grid of +-2 mm / +-2 deg in 0.5 steps (81 patterns), then `repeats`
/// further patterns drawn from the grid with `seed` (the paper recorded 131 trials: 50 repeats).
std::vector<PlannedTrial> paperTrainingPlan(int repeats = 50, std::uint64_t seed = 1);

/// The paper's validation set (Table 5): state 1 at nine small offsets and each error state at
/// one offset, `perPattern` trials each (5: 45 successes and 40 errors, 85 trials).
std::vector<PlannedTrial> paperValidationPlan(int perPattern = 5, std::uint64_t seed = 2);

} // namespace snapid::cell
