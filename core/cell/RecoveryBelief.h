// SPDX-License-Identifier: Apache-2.0
// What all attempts of one recovery say about the start offset (method.md, section 11): each
// attempt's state distribution is evidence about the offset as it was then (the start offset plus
// the corrections made so far), so a retry's decision also weighs the earlier attempts.
#pragma once

#include "cell/StateRule.h"
#include "method/TreeCalibration.h"

#include <vector>

namespace snapid::cell {

struct RecoveryBeliefSettings {
    double rangeX_mm = 2.0;       ///< start offsets considered: |dx| up to this (the paper's campaign range)
    double rangeThetaZ_deg = 2.0; ///< and |dtheta_z| up to this
    double resolution = 0.05;     ///< grid step over that box (mm and deg)
    /// Smallest weight an attempt gives any state: no single identification rules a state out.
    double likelihoodFloor = 0.01;
    StateDeadZone deadZone;       ///< the offsets' states (StateRule.h)
};

/// A grid over the start offsets in the box. The prior gives every state the same weight (spread
/// evenly over its offsets), so the first attempt alone decides as its identification did.
class RecoveryBelief {
public:
    explicit RecoveryBelief(const RecoveryBeliefSettings& settings = {});

    /// An attempt made at start offset + `correction` identified `states` (P(state s) at [s - 1]).
    void observe(const snapid::StateDistribution& states, const snapid::Offset& correction);
    /// P(state) of the offset start + `correction` given every attempt observed.
    snapid::StateDistribution statesAt(const snapid::Offset& correction) const;
    /// The most probable of statesAt(correction); ties go to `preferred`, then the lower state.
    int mostProbableState(const snapid::Offset& correction, int preferred) const;
    /// The same among the error states 2..9 (`preferred`: an error state).
    int mostProbableError(const snapid::Offset& correction, int preferred) const;

private:
    struct Cell {
        snapid::Offset start;
        double weight = 0.0;
    };
    RecoveryBeliefSettings _settings;
    std::vector<Cell> _cells;
};

} // namespace snapid::cell
