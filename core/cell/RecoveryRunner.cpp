// SPDX-License-Identifier: Apache-2.0
#include "cell/RecoveryRunner.h"

#include "cell/SafeRobotArm.h"
#include "method/Error.h"
#include "method/State.h"

#include <algorithm>

namespace snapid::cell {

namespace {

nlohmann::json offsetJson(const PoseOffset& o) { return {{"dx_mm", o.dx_mm}, {"dtheta_z_deg", o.dtheta_z_deg}}; }

// The plan of one attempt as runRecovery executes it: an error's "insert again" is the next
// attempt's identified insertion, and with no retries left the part is only backed off.
snapid::MotionPlan attemptPlan(snapid::MotionPlan plan, bool lastAttempt) {
    if (plan.state == snapid::kSuccessState) return plan;
    std::vector<snapid::MotionStep> kept;
    for (const snapid::MotionStep& step : plan.steps) {
        if (step.kind == snapid::MotionKind::Insert) break;
        if (lastAttempt && step.kind == snapid::MotionKind::Shift) break;
        kept.push_back(step);
    }
    plan.steps = std::move(kept);
    return plan;
}

// Before any motion: a run allowed more corrections than the safety envelope is refused.
void refuseRetriesBeyondEnvelope(const CellDevices& devices, const RecoveryRunSettings& settings) {
    if (const SafetyEnvelope* envelope = safetyEnvelopeOf(devices.arm)) {
        const SafetyVerdict v = envelope->checkRetries(settings.recovery.maxRetries);
        if (!v.allowed) throw ArmError(v.reason + " (recovery refused)");
    }
}

// The state this attempt's plan corrects: its decision weighed with the earlier attempts' (each at
// its own corrected offset). A state other than the decision's is reported as a step.
int plannedState(RecoveryBelief& belief, const IdentifiedInsertion& insertion, const PoseOffset& current,
                 const PoseOffset& start, const RecoveryRunSettings& settings,
                 const std::function<void(const RecoveryStep&)>& collect, const CellDevices& devices) {
    const snapid::Decision& d = insertion.decision;
    if (!settings.useEveryAttempt) return d.state;
    const snapid::Offset correction{current.dx_mm - start.dx_mm, current.dtheta_z_deg - start.dtheta_z_deg};
    belief.observe(d.distribution, correction);
    // Continuing ends the run, seated or not: only the attempt's own decision continues. The
    // belief chooses which error to correct.
    if (d.state == snapid::kSuccessState) return d.state;
    const int state = belief.mostProbableError(correction, d.state);
    if (state != d.state) {
        RecoveryStep step = recoveryStepNow(devices, insertion.origin, RecoveryStepKind::Decide,
                                            "with the earlier attempts: state " + std::to_string(state));
        step.state = state;
        collect(step);
    }
    return state;
}

} // namespace

RecoveryRun recoverFrom(const CellDevices& devices, const snapid::Model& model, const IdentifiedInsertion& first,
                        const RecoveryRunSettings& settings, const std::function<void(const RecoveryStep&)>& onStep,
                        const std::atomic<bool>* cancel) {
    refuseRetriesBeyondEnvelope(devices, settings);
    RecoveryRun result;
    result.offset = first.offset;
    result.finalOffset = first.offset;
    const auto collect = [&](const RecoveryStep& step) {
        result.steps.push_back(step);
        if (onStep) onStep(step);
    };
    const int attempts = 1 + std::max(0, settings.recovery.maxRetries);
    IdentifiedInsertion insertion = first;
    RecoveryBelief belief(settings.belief);
    for (int attempt = 1;; ++attempt) {
        result.decisions.push_back(insertion.decision);
        const int state = plannedState(belief, insertion, result.finalOffset, first.offset, settings, collect, devices);
        result.plannedStates.push_back(state);
        const bool last = attempt == attempts;
        const snapid::MotionPlan plan = attemptPlan(
            snapid::planRecovery(state, plannedInsertedDepth_mm(insertion, settings.recovery), settings.recovery),
            last);
        const PlanExecution done = executeRecoveryPlan(devices, plan, insertion.origin, settings, collect, cancel);
        result.finalOffset.dx_mm += done.correction.dx_mm;
        result.finalOffset.dtheta_z_deg += done.correction.dtheta_z_deg;
        result.attempts = attempt;
        if (done.end == PlanExecution::End::Stopped) {
            result.end = PlanExecution::End::Stopped;
            return result;
        }
        if (plan.state == snapid::kSuccessState || last) {
            if (plan.state == snapid::kSuccessState) {
                result.seated = done.seated;
            } else {
                result.seated = devices.fixture.partSeated();
                collect(recoveryStepNow(devices, insertion.origin, RecoveryStepKind::Outcome,
                                        result.seated ? "seated" : "not seated: no retries left"));
            }
            return result;
        }
        insertion = identifyInsertionAgain(devices, model, insertion, done.correction, settings, collect, cancel);
    }
}

RecoveryRun runRecovery(const CellDevices& devices, const snapid::Model& model, const PoseOffset& offset,
                        std::uint64_t seed, const RecoveryRunSettings& settings,
                        const std::function<void(const RecoveryStep&)>& onStep, const std::atomic<bool>* cancel) {
    refuseRetriesBeyondEnvelope(devices, settings);
    std::vector<RecoveryStep> steps;
    const auto collect = [&](const RecoveryStep& step) {
        steps.push_back(step);
        if (onStep) onStep(step);
    };
    const IdentifiedInsertion first = identifyInsertion(devices, model, offset, seed, settings, collect, cancel);
    RecoveryRun result = recoverFrom(devices, model, first, settings, collect, cancel);
    if (result.end == PlanExecution::End::Stopped) throw snapid::Cancelled();
    result.offset = offset;
    result.steps = std::move(steps);
    return result;
}

nlohmann::json recoveryRunJson(const RecoveryRun& run) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : run.steps) steps.push_back(recoveryStepJson(s));
    nlohmann::json decisions = nlohmann::json::array();
    for (size_t i = 0; i < run.decisions.size(); ++i) {
        nlohmann::json d = decisionJson(run.decisions[i]);
        if (i < run.plannedStates.size()) d["planned_state"] = run.plannedStates[i];
        decisions.push_back(std::move(d));
    }
    return {{"offset", offsetJson(run.offset)},
            {"final_offset", offsetJson(run.finalOffset)},
            {"seated", run.seated},
            {"outcome", run.seated ? "seated" : "not seated"},
            {"attempts", run.attempts},
            {"retries", std::max(0, run.attempts - 1)},
            {"decisions", decisions},
            {"steps", steps}};
}

} // namespace snapid::cell
