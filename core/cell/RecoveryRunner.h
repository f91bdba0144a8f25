// SPDX-License-Identifier: Apache-2.0
// One assembly with online identification and recovery (method.md "Online identification",
// "Recovery"; the paper's section 4.6) on the device interfaces, reported step by step.
#pragma once

#include "cell/RecoveryExecution.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace snapid::cell {

struct RecoveryRun {
    bool seated = false;
    int attempts = 0;                          ///< insertions made (1 + retries used)
    PoseOffset offset;                         ///< the commanded start offset
    PoseOffset finalOffset;                    ///< offset of the last insertion (with corrections)
    std::vector<snapid::Decision> decisions;   ///< one per attempt
    std::vector<int> plannedStates;            ///< per attempt: the state its plan corrected (RecoveryBelief)
    std::vector<RecoveryStep> steps;
    /// Stopped: a plan's motion was ended by Stop (recoverFrom(); runRecovery throws instead).
    PlanExecution::End end = PlanExecution::End::Completed;
};

/// Runs one assembly at `offset` (seed for the virtual cell's part) with `model`: per attempt the
/// insertion stops at the model's assembly t_span; the assembly tree identifies; when uncertain
/// (and the model has probing trees) both probing phases run and decide() chooses; planRecovery()
/// gives the motions for the state most probable given every attempt so far (RecoveryBelief:
/// the first attempt's is its decision's; settings.useEveryAttempt false: each decision's): state 1 continues the insertion and the outcome is read; an error retreats,
/// shifts and inserts again, up to recovery.maxRetries times. Every executed step is checked
/// against the RecoverySettings bounds (std::logic_error otherwise). `onStep` sees each step as
/// it completes. Throws snapid::Cancelled when `cancel` is set or the arm is stopped. One attempt
/// is identifyInsertion() (then identifyInsertionAgain()) and executeRecoveryPlan() of
/// RecoveryExecution.h, the same calls as the Studio's Run workflow.
RecoveryRun runRecovery(const CellDevices& devices, const snapid::Model& model, const PoseOffset& offset,
                        std::uint64_t seed, const RecoveryRunSettings& settings = {},
                        const std::function<void(const RecoveryStep&)>& onStep = {},
                        const std::atomic<bool>* cancel = nullptr);

/// The recovery loop of runRecovery after its first identification: from `first` (the arm where
/// its decision was taken) the plan of each attempt, the next attempt identified again after an
/// error's retreat and shift, up to recovery.maxRetries retries. The Studio's Run workflow carries
/// out a run's plan with it after the user has looked at the decision. The result's steps and
/// decisions start with the plan of `first` (its decision first); a plan ended by Stop ends the
/// run as End::Stopped. Throws as runRecovery does (snapid::Cancelled during an identification).
RecoveryRun recoverFrom(const CellDevices& devices, const snapid::Model& model, const IdentifiedInsertion& first,
                        const RecoveryRunSettings& settings = {},
                        const std::function<void(const RecoveryStep&)>& onStep = {},
                        const std::atomic<bool>* cancel = nullptr);

/// The run as one JSON document (steps, decisions with their paths, outcome).
nlohmann::json recoveryRunJson(const RecoveryRun& run);

} // namespace snapid::cell
