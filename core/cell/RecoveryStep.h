// SPDX-License-Identifier: Apache-2.0
// One reported step of a run with online identification and recovery (reset, approach, assembly,
// identify, probe, decide, plan motions, outcome), as the runners report and the Studio shows it.
#pragma once

#include "cell/RobotArm.h"
#include "method/RecoveryPlanner.h"

#include <optional>
#include <string>
#include <string_view>

namespace snapid::cell {

enum class RecoveryStepKind {
    Reset,     ///< a new part in the gripper
    Approach,  ///< to the start pose with the offset
    Assembly,  ///< the insertion, stopped at the model's t_span
    Identify,  ///< the assembly tree's result
    Probe,     ///< both probing phases and their trees' results
    Decide,    ///< the state acted on
    Motion,    ///< one step of the recovery plan (continue, retreat, shift)
    Outcome,   ///< seated or not
};

std::string_view recoveryStepKey(RecoveryStepKind kind); ///< "reset", "approach", "assembly", ...

struct RecoveryStep {
    int attempt = 1;                           ///< 1: the first insertion; k: after k-1 corrections
    RecoveryStepKind kind = RecoveryStepKind::Reset;
    std::string description;                   ///< one line for logs and the Studio
    std::optional<int> state;                  ///< Identify, Probe (chosen), Decide
    bool uncertain = false;                    ///< Identify: the assembly path was uncertain
    std::optional<snapid::MotionStep> motion;  ///< Motion: the plan step executed
    std::optional<MoveEnd> moveEnd;            ///< Assembly, Motion: how the move ended
    double depth_mm = 0.0;                     ///< TCP below the attempt's start pose, after the step
    double time_s = 0.0;                       ///< sensor clock since the part was reset
};

} // namespace snapid::cell
