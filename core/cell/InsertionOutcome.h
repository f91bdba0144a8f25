// SPDX-License-Identifier: Apache-2.0
// The outcome a real cell's force profile suggests for an insertion: a snap-through (the force
// rises while the hooks deflect, then drops as they latch) or a jam (the force climbs to the
// limit and the motion stops there). The operator confirms it; the virtual cell knows the truth.
#pragma once

#include "method/Profile.h"

#include <optional>
#include <string>

namespace snapid::cell {

struct InsertionOutcomeSettings {
    double forceLimit_N = 150.0;   ///< the procedure's force limit (TrialProcedureSettings)
    double jamFraction = 0.95;     ///< |F| at this fraction of the limit counts as stopped on it
    double minPeak_N = 5.0;        ///< a peak below this is no contact at all: unclear
    double dropFraction = 0.35;    ///< the snap: Fz falls by this fraction of its peak ...
    double dropWindow_s = 0.15;    ///< ... within this time after the peak
};

struct InsertionOutcome {
    std::optional<bool> seated;    ///< true: snap-through, false: jam; nothing: unclear
    double peakFz_N = 0.0;
    double drop_N = 0.0;           ///< the largest fall of Fz within the window after the peak
    std::string reason;            ///< one line for the operator
};

/// Classifies the insertion that should seat the part (the assembly phase without probing, the
/// completing insertion with it). Fz is the zeroed axial force (+z the insertion direction;
/// its sign does not matter here: the magnitude is used).
InsertionOutcome classifyInsertion(const snapid::Profile& insertion, const InsertionOutcomeSettings& settings = {});

} // namespace snapid::cell
