// The settings of the paper's trial procedure (approach, zero, assembly motion, optional probing,
// completion); the procedure itself is runTrial (CellTrial.h), on the device interfaces.
#pragma once

#include "cell/StateRule.h"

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
    double probeBackoff_mm = 1.0;         ///< -z before probing (probeBackoffTravel_mm, CellTrial.h)
    /// > 0: the back-off adds the wrist compliance's axial compression at the stop (zeroed Fz /
    /// this stiffness) so that the part, not only the tool, rises by probeBackoff_mm. Default 0:
    /// the tool moves probeBackoff_mm, as the paper's robot does (docs/virtual-cell.md, "Probing").
    double backoffAxialStiffness_N_per_mm = 0.0;
    double maxBackoffCompensation_mm = 3.0; ///< cap of that addition (a force-limited jam: 150 N)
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

} // namespace snapid::cell
