// SPDX-License-Identifier: Apache-2.0
// The score scatter's training curves of one phase during a live collection: read once from the
// dataset the view was given, then grown by resampling only the trials appended since.
#pragma once

#include "method/Dataset.h"
#include "method/Phase.h"
#include "method/TreeBuilder.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace snapid::widgets {

/// The trials a view was given (`given`, never changed) and those appended after them, in order.
/// Immutable pieces, so a worker thread reads them while the GUI thread appends more.
struct ScatterTrials {
    std::shared_ptr<const Dataset> given;
    std::vector<std::shared_ptr<const Trial>> appended; ///< (a slice of) the trials after `given`'s
    std::size_t firstAppended = 0; ///< the index, counting `given`'s trials, of appended.front()
};

/// A phase's curves (phaseTrainingData) of the first `trialsRead` trials.
struct PhaseCurves {
    std::shared_ptr<const PhaseTrainingData> data;
    std::size_t trialsRead = 0;
};

/// `previous` (empty: nothing read yet) grown to the first `total` trials of `trials`: only the
/// trials from previous.trialsRead on are resampled, so the result equals phaseTrainingData() of
/// those `total` trials, row for row. `trials.appended` must hold the trials from
/// max(previous.trialsRead, given's size) to `total`. Throws as phaseTrainingData() does.
PhaseCurves grownPhaseCurves(PhaseCurves previous, const ScatterTrials& trials, std::size_t total, Phase phase,
                             double tSpanSeconds, double rateHz);

} // namespace snapid::widgets
