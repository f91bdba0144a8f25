// SPDX-License-Identifier: Apache-2.0
// The settings of a run with online identification and recovery on a cell: shared by the
// separate calls (RecoveryExecution.h) and the one-call runner with retries (RecoveryRunner.h).
#pragma once

#include "cell/RecoveryBelief.h"
#include "cell/TrialProcedure.h"
#include "method/Identifier.h"
#include "method/RecoveryPlanner.h"

namespace snapid::cell {

/// The recovery settings for the virtual cell's default part: the full insertion from the start
/// pose is assemblyTravel + completionTravel (9.5 mm), deeper than the planner's 6 mm default,
/// since the part seats 6.7 mm below the start pose. Every move still stops at the force limit.
snapid::RecoverySettings cellRecoverySettings(const TrialProcedureSettings& procedure = {});

struct RecoveryRunSettings {
    snapid::IdentifySettings identify;
    snapid::RecoverySettings recovery = cellRecoverySettings(); ///< steps, speeds, maxRetries, bounds
    TrialProcedureSettings procedure;   ///< approach, settle, probing moves, force limit, margins
    bool probeWhenUncertain = true;     ///< false: decide from the assembly alone
    /// The retries' offsets and states (runRecovery): each retry is planned from every attempt.
    RecoveryBeliefSettings belief;
    bool useEveryAttempt = true;        ///< false: each attempt is planned from its own decision alone
};

} // namespace snapid::cell
