// One simulated trial of the paper's procedure: approach, zero, assembly motion, optional probing,
// completion; returns the recorded Trial and what happened.
#pragma once

#include "cell/StateRule.h"
#include "cell/VirtualCellWorld.h"
#include "method/Dataset.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snapid::cell {

/// Where the completing insertion after probing starts.
enum class CompletionStart {
    /// Back to the start pose (the part lifts off, the compliance relaxes), then the whole insertion
    /// again: the outcome is the offset's own. Default: a part jammed on the rim is still pressed
    /// onto it after the 1 mm back-off, and the probing moves can drag it over its latch.
    StartPose,
    /// Straight on from where probing left the part (down the 1 mm back-off and onwards).
    ProbePose,
};

/// method.md "The cell and the task"; the defaults reproduce the paper's motion.
struct TrialProcedureSettings {
    bool probing = true;                  ///< record probe_px / probe_nx before completing
    double approachSpeed_mm_s = 20.0;
    double approachAccel_mm_s2 = 200.0;
    double settle_s = 0.2;                ///< rest at the start pose before zeroing
    double assemblyTravel_mm = 6.0;       ///< the assembly motion in +z
    double assemblySpeed_mm_s = 3.0;
    double assemblyAccel_mm_s2 = 30.0;
    double assemblyStop_s = 2.0;          ///< with probing: stop here (>= the largest t_span)
    double probeBackoff_mm = 1.0;         ///< -z before probing
    double probeTravel_mm = 2.0;          ///< +-x per probing move
    double probeSpeed_mm_s = 2.0;         ///< 2 mm at 2 mm/s, 20 mm/s^2: 1.1 s per move
    double probeAccel_mm_s2 = 20.0;
    double probeRecord_s = 1.1;           ///< each probing phase covers at least this
    double recordMargin_s = 0.03;         ///< extra samples after each phase
    double completionTravel_mm = 3.5;     ///< the final +z move (or beyond the 6 mm without probing)
    CompletionStart completionStart = CompletionStart::StartPose;
    double forceLimit_N = 150.0;          ///< every contact move stops when the zeroed |F| reaches it
    StateDeadZone deadZone;
};

struct TrialDiagnostics {
    double assemblyPeakFz_N = 0.0;  ///< max measured Fz in the recorded assembly phase
    double peakFz_N = 0.0;          ///< max measured Fz over assembly, probing and completion
    bool snapped = false;           ///< all hooks past their latch lips at the end
    bool seated = false;            ///< snapped and the seat face on the rim
    bool jammed = false;            ///< a hook or corner rested on the rim during the trial
    bool completionStoppedOnForce = false;
    std::optional<double> firstContact_s; ///< from the start of the assembly motion
    std::optional<double> snap_s;         ///< all hooks snapped, from the start of the assembly motion
    snapid::Profile completion;     ///< the completing insertion, from its start (with probing)
    std::vector<HookContactState> finalHooks;
    std::uint64_t seed = 0;
};

struct SimulatedTrial {
    snapid::Trial trial;       ///< id, offset, state, outcome and the recorded phases
    PoseOffset offset;         ///< the full commanded offset
    TrialDiagnostics diagnostics;
};

/// Runs one trial at `offset` on `world` (which is reset with `seed`). With probing the assembly
/// phase is recorded from the start of the descent until it stops at assemblyStop_s, then
/// probe_px and probe_nx are recorded, then the insertion is completed to observe the outcome;
/// without probing the assembly runs to completion and is recorded whole. The world's sample
/// callback still receives every sample.
SimulatedTrial runSnapTrial(VirtualCellWorld& world, const std::string& id, const PoseOffset& offset,
                            std::uint64_t seed, const TrialProcedureSettings& settings = {});

} // namespace snapid::cell
