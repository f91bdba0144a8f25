// SPDX-License-Identifier: Apache-2.0
// Identification and recovery as two separate calls, for a person who looks at the decision and
// the plan before any corrective motion (the Studio's Run workflow): identifyInsertion() runs the
// insertion up to t_span and identifies (probing when uncertain); executeRecoveryPlan() later runs
// one plan of planRecovery() from where the arm was left. runRecovery (RecoveryRunner.h), the
// one-call version with retries, is built on these calls.
#pragma once

#include "cell/CellTrial.h"
#include "cell/RecoveryRunSettings.h"
#include "cell/RecoveryStep.h"
#include "method/Identifier.h"
#include "method/Model.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace snapid::cell {

/// Where the depths and times of a run's steps are measured from.
struct RecoveryOrigin {
    double startZ_mm = 0.0; ///< TCP z at the start pose (task frame)
    double t0_s = 0.0;      ///< sensor clock when the part was reset
    int attempt = 1;        ///< the insertion the steps belong to (RecoveryStep::attempt)
};

/// One insertion stopped at the model's t_span and identified; the arm rests where the decision
/// was taken (after probing: backed off and back at the probing's centre).
struct IdentifiedInsertion {
    PoseOffset offset;
    std::uint64_t seed = 0;
    snapid::Decision decision;
    std::map<snapid::Phase, snapid::Profile> phases; ///< assembly; probe_px and probe_nx when probed
    double depth_mm = 0.0;                           ///< TCP below the start pose at the decision
    RecoveryOrigin origin;
    std::vector<RecoveryStep> steps;                 ///< reset, approach, assembly, identify, [probe], decide
};

/// Reset, start pose at `offset`, settle, zero, the insertion stopped at the assembly t_span, the
/// assembly tree; when its path is uncertain (and settings.probeWhenUncertain and the model has
/// probing trees) both probing phases and decide(). `onStep` sees each step. Throws
/// snapid::Cancelled when `cancel` is set or the arm is stopped, DataError without an assembly tree.
IdentifiedInsertion identifyInsertion(const CellDevices& devices, const snapid::Model& model, const PoseOffset& offset,
                                      std::uint64_t seed, const RecoveryRunSettings& settings = {},
                                      const std::function<void(const RecoveryStep&)>& onStep = {},
                                      const std::atomic<bool>* cancel = nullptr);

/// The next attempt after a correction (runRecovery's retries): from where the arm is (the
/// corrected start pose, after the plan's retreat and shift), settle, zero, the insertion at
/// settings.recovery.insertionSpeed_mm_s stopped at t_span and identified as identifyInsertion()
/// does. Depths are measured from the current pose, times from `previous`'s reset; the result's
/// offset is previous.offset + `correction`, its origin.attempt previous.origin.attempt + 1.
IdentifiedInsertion identifyInsertionAgain(const CellDevices& devices, const snapid::Model& model,
                                           const IdentifiedInsertion& previous, const PoseOffset& correction,
                                           const RecoveryRunSettings& settings = {},
                                           const std::function<void(const RecoveryStep&)>& onStep = {},
                                           const std::atomic<bool>* cancel = nullptr);

/// A step as the runners report it: depth below origin.startZ_mm and time since origin.t0_s now.
RecoveryStep recoveryStepNow(const CellDevices& devices, const RecoveryOrigin& origin, RecoveryStepKind kind,
                             std::string description);

/// The plan's depth for an identification: the TCP depth clamped to [0, insertion depth].
double plannedInsertedDepth_mm(const IdentifiedInsertion& insertion, const snapid::RecoverySettings& recovery);

/// Reset, start pose at `offset` and a straight insertion of `depth_mm` (force limited): a replica
/// of an identification's end pose on another cell (a fast virtual cell simulating a real cell's plan).
RecoveryOrigin reachInsertionDepth(const CellDevices& devices, const PoseOffset& offset, std::uint64_t seed,
                                   double depth_mm, const RecoveryRunSettings& settings = {},
                                   const std::atomic<bool>* cancel = nullptr);

/// How one executed plan ended.
struct PlanExecution {
    enum class End { Completed, Stopped };
    End end = End::Completed;
    bool seated = false;             ///< Completed: CellFixture::partSeated() after the last step
                                     ///< (false, not read, when the plan ends without an insertion)
    std::vector<RecoveryStep> steps; ///< one Motion step per executed (or stopped) plan step, then
                                     ///< Outcome (when read)
    PoseOffset correction;           ///< the shifts executed (dx, dtheta_z)
};

/// Executes every step of `plan` from the arm's current pose: each step is checked against the
/// safety envelope (ArmError when refused) and the settings' recovery bounds (std::logic_error)
/// before it moves; a step ended by Stop (or `cancel`) is recorded with MoveEnd::Stopped and ends
/// the execution as Stopped, nothing after it moves. Completed: when the plan's last step is an
/// insertion (Continue or Insert) the outcome from partSeated(); a plan cut before its insertion
/// (runRecovery's retreat and shift between attempts) leaves the part out and reads no outcome.
PlanExecution executeRecoveryPlan(const CellDevices& devices, const snapid::MotionPlan& plan,
                                  const RecoveryOrigin& origin, const RecoveryRunSettings& settings = {},
                                  const std::function<void(const RecoveryStep&)>& onStep = {},
                                  const std::atomic<bool>* cancel = nullptr);

/// The JSON of one step (the same fields as recoveryRunJson's steps).
nlohmann::json recoveryStepJson(const RecoveryStep& step);
/// The JSON of a decision (the same fields as recoveryRunJson's decisions).
nlohmann::json decisionJson(const snapid::Decision& decision);

} // namespace snapid::cell
