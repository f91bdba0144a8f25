// SPDX-License-Identifier: Apache-2.0
// Test and report helper: one trial of runTrial (CellTrial.h) on a VirtualCell, plus what only the
// virtual world knows afterwards (snapped, jammed, contact and snap times, the hook states).
#pragma once

#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"

#include <optional>
#include <string>
#include <vector>

namespace snapid::cell {

struct VirtualTrialRun {
    RecordedTrial recorded;
    bool snapped = false;                  ///< all hooks past their latch lips at the end
    bool jammed = false;                   ///< a hook or corner rested on the rim during the trial
    std::optional<double> firstContact_s;  ///< from the start of the assembly motion
    std::optional<double> snap_s;          ///< all hooks snapped, from the start of the assembly motion
    std::vector<HookContactState> finalHooks;

    const snapid::Trial& trial() const { return recorded.trial; }
    const snapid::Profile& phase(snapid::Phase p) const { return recorded.trial.phases.at(p); }
};

/// runTrial on `cell`'s devices (behind the safety envelope, as campaigns and simulatePlan run it).
inline VirtualTrialRun runVirtualTrial(VirtualCell& cell, const std::string& id, const PoseOffset& offset,
                                       std::uint64_t seed, const TrialProcedureSettings& settings = {}) {
    VirtualTrialRun r;
    r.recorded = runTrial(cell.devices(), id, offset, seed, settings);
    const VirtualCellWorld& w = cell.world();
    const double t0 = r.recorded.assemblyStart_s;
    r.snapped = w.allHooksSnapped();
    r.jammed = w.jammedSinceReset();
    if (w.firstContactTime_s()) r.firstContact_s = *w.firstContactTime_s() - t0;
    if (w.snapTime_s()) r.snap_s = *w.snapTime_s() - t0;
    r.finalHooks = w.hookStates();
    return r;
}

} // namespace snapid::cell
