// One assembly with online identification and recovery (method.md "Online identification",
// "Recovery"; the paper's section 4.6) on the device interfaces, reported step by step.
#pragma once

#include "cell/CellTrial.h"
#include "method/Identifier.h"
#include "method/Model.h"
#include "method/RecoveryPlanner.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
};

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

struct RecoveryRun {
    bool seated = false;
    int attempts = 0;                          ///< insertions made (1 + retries used)
    PoseOffset offset;                         ///< the commanded start offset
    PoseOffset finalOffset;                    ///< offset of the last insertion (with corrections)
    std::vector<snapid::Decision> decisions;   ///< one per attempt
    std::vector<RecoveryStep> steps;
};

/// Runs one assembly at `offset` (seed for the virtual cell's part) with `model`: per attempt the
/// insertion stops at the model's assembly t_span; the assembly tree identifies; when uncertain
/// (and the model has probing trees) both probing phases run and decide() chooses; planRecovery()
/// gives the motions: state 1 continues the insertion and the outcome is read; an error retreats,
/// shifts and inserts again, up to recovery.maxRetries times. Every executed step is checked
/// against the RecoverySettings bounds (std::logic_error otherwise). `onStep` sees each step as
/// it completes. Throws snapid::Cancelled when `cancel` is set or the arm is stopped. One attempt
/// is identifyInsertion() (then identifyInsertionAgain()) and executeRecoveryPlan() of
/// RecoveryExecution.h, the same calls as the Studio's Run workflow.
RecoveryRun runRecovery(const CellDevices& devices, const snapid::Model& model, const PoseOffset& offset,
                        std::uint64_t seed, const RecoveryRunSettings& settings = {},
                        const std::function<void(const RecoveryStep&)>& onStep = {},
                        const std::atomic<bool>* cancel = nullptr);

/// The run as one JSON document (steps, decisions with their paths, outcome).
nlohmann::json recoveryRunJson(const RecoveryRun& run);

} // namespace snapid::cell
