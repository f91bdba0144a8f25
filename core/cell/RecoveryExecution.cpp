// SPDX-License-Identifier: Apache-2.0
#include "cell/RecoveryExecution.h"
#include "method/NumberText.h"

#include "cell/SafeRobotArm.h"
#include "cell/TrialRecorder.h"
#include "method/Error.h"
#include "method/State.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snapid::cell {

namespace {

// Step texts are shown, logged and stored in run records: '.' whatever the locale.
std::string format(const char* fmt, double a = 0.0, double b = 0.0) { return snapid::formatNumbers(fmt, a, b); }

// The executor's own guard: whatever the planner returns, no step leaves the settings' bounds.
void checkWithinBounds(const snapid::MotionStep& step, const snapid::RecoverySettings& r) {
    constexpr double eps = 1e-9;
    const double fastest = std::max(r.approachSpeed_mm_s, r.insertionSpeed_mm_s);
    if (std::abs(step.dx_mm) > std::min(r.stepX_mm, r.maxStepX_mm) + eps ||
        std::abs(step.dthetaZ_deg) > std::min(r.stepThetaZ_deg, r.maxStepThetaZ_deg) + eps ||
        step.dy_mm != 0.0 || std::abs(step.dz_mm) > r.insertionDepth_mm + eps || !(step.speed_mm_s > 0.0) ||
        step.speed_mm_s > fastest + eps)
        throw std::logic_error("recovery: the step '" + step.description + "' exceeds the recovery bounds");
}

/// The device calls of one identification or execution, with the cancel checks and step reports.
class Steps {
public:
    Steps(const CellDevices& d, const std::function<void(const RecoveryStep&)>& onStep, const std::atomic<bool>* cancel)
        : motions(d.arm, cancel), _d(d), _onStep(onStep) {}

    double depth() const { return _d.arm.tcpPose().position_mm.z() - origin.startZ_mm; }
    RecoveryStep& report(std::vector<RecoveryStep>& into, RecoveryStepKind kind, std::string description) {
        into.push_back(recoveryStepNow(_d, origin, kind, std::move(description)));
        return into.back();
    }
    void publish(const RecoveryStep& step) const {
        if (_onStep) _onStep(step);
    }

    TrialMotions motions;
    RecoveryOrigin origin;

private:
    const CellDevices& _d;
    const std::function<void(const RecoveryStep&)>& _onStep;
};

nlohmann::json pathJson(const snapid::PhasePath& path) {
    nlohmann::json visits = nlohmann::json::array();
    for (const auto& v : path.visits)
        visits.push_back({{"node", v.nodeId}, {"component", v.component}, {"score", v.score},
                          {"probability", v.probability}, {"accuracy", v.accuracy}});
    return {{"phase", std::string(snapid::phaseKey(path.phase))}, {"state", path.state}, {"visits", visits}};
}

const snapid::PhaseModel& assemblyTree(const snapid::Model& model) {
    const snapid::PhaseModel* assembly = model.phase(snapid::Phase::Assembly);
    if (!assembly) throw snapid::DataError("recovery: the model has no assembly tree");
    return *assembly;
}

// One attempt from the arm's pose at steps.origin: settle, zero, the insertion over the whole
// depth stopped at t_span (the profile covers t_span even when the force limit stopped the move
// earlier), the assembly tree, probing when uncertain, and decide().
void insertAndIdentify(const CellDevices& d, const snapid::Model& model, const RecoveryRunSettings& s,
                       const MotionSpeed& insertion, const char* assemblyDescription, Steps& steps,
                       IdentifiedInsertion& result) {
    const TrialProcedureSettings& p = s.procedure;
    const snapid::PhaseModel& assemblyModel = assemblyTree(model);
    const double tSpan = assemblyModel.tSpanSeconds;
    const std::string where = "attempt " + std::to_string(steps.origin.attempt) + " ";
    TrialRecorder recorder(d.sensor);
    steps.motions.hold(p.settle_s);
    d.sensor.zero();

    StopCondition stop = forceLimitStop(p);
    stop.maxDuration_s = tSpan;
    RecordedMove assembly = recordMove(steps.motions, d.sensor, recorder,
                                       moveAlongXz(0.0, s.recovery.insertionDepth_mm), insertion, stop, tSpan, p,
                                       announcing(d.phaseStarted, snapid::Phase::Assembly));
    const MoveEnd end = assembly.end;
    result.phases[snapid::Phase::Assembly] = std::move(assembly.profile);
    {
        RecoveryStep& step =
            steps.report(result.steps, RecoveryStepKind::Assembly, format(assemblyDescription, tSpan, steps.depth()));
        step.moveEnd = end;
        steps.publish(step);
    }

    const snapid::PhasePath path =
        snapid::identifyPhase(assemblyModel, result.phases.at(snapid::Phase::Assembly), where + "assembly");
    const bool uncertain = path.uncertain(s.identify);
    {
        RecoveryStep& step = steps.report(result.steps, RecoveryStepKind::Identify,
                                          format("assembly tree: state %.0f", path.state) +
                                              (uncertain ? " (uncertain)" : " (certain)"));
        step.state = path.state;
        step.uncertain = uncertain;
        steps.publish(step);
    }

    std::optional<snapid::PhasePath> px, nx;
    if (uncertain && s.probeWhenUncertain && model.hasProbing()) {
        ProbingPhases probes = runProbing(steps.motions, d.sensor, recorder, p, d.phaseStarted);
        result.phases[snapid::Phase::ProbePx] = std::move(probes.px);
        result.phases[snapid::Phase::ProbeNx] = std::move(probes.nx);
        px = snapid::identifyPhase(*model.phase(snapid::Phase::ProbePx), result.phases.at(snapid::Phase::ProbePx),
                                   where + "probe_px");
        nx = snapid::identifyPhase(*model.phase(snapid::Phase::ProbeNx), result.phases.at(snapid::Phase::ProbeNx),
                                   where + "probe_nx");
        steps.publish(steps.report(result.steps, RecoveryStepKind::Probe,
                                   format("probing: +x tree state %.0f, -x tree state %.0f", px->state, nx->state)));
    }
    result.decision = snapid::decide(path, px, nx, s.identify);
    {
        const std::string how =
            result.decision.probed ? " after probing" : (uncertain ? " (uncertain, no probing model)" : "");
        RecoveryStep& step = steps.report(result.steps, RecoveryStepKind::Decide,
                                          format("identified state %.0f", result.decision.state) + how);
        step.state = result.decision.state;
        steps.publish(step);
    }
    result.depth_mm = steps.depth();
    result.origin = steps.origin;
}

} // namespace

RecoveryStep recoveryStepNow(const CellDevices& d, const RecoveryOrigin& origin, RecoveryStepKind kind,
                             std::string description) {
    RecoveryStep step;
    step.attempt = origin.attempt;
    step.kind = kind;
    step.description = std::move(description);
    step.depth_mm = d.arm.tcpPose().position_mm.z() - origin.startZ_mm;
    step.time_s = d.sensor.now_s() - origin.t0_s;
    return step;
}

IdentifiedInsertion identifyInsertion(const CellDevices& d, const snapid::Model& model, const PoseOffset& offset,
                                      std::uint64_t seed, const RecoveryRunSettings& s,
                                      const std::function<void(const RecoveryStep&)>& onStep,
                                      const std::atomic<bool>* cancel) {
    const TrialProcedureSettings& p = s.procedure;
    assemblyTree(model); // before any motion
    Steps steps(d, onStep, cancel);
    IdentifiedInsertion result;
    result.offset = offset;
    result.seed = seed;

    steps.motions.check();
    d.fixture.resetPart(seed);
    steps.origin = {d.arm.tcpPose().position_mm.z(), d.sensor.now_s(), 1};
    steps.publish(steps.report(result.steps, RecoveryStepKind::Reset, "new part in the gripper"));
    steps.motions.check();
    d.arm.moveToStartPose(offset, approachSpeed(p));
    steps.origin.startZ_mm = d.arm.tcpPose().position_mm.z();
    steps.publish(steps.report(result.steps, RecoveryStepKind::Approach,
                               format("start pose with offset dx %+.2f mm, dθz %+.2f°", offset.dx_mm,
                                      offset.dtheta_z_deg)));
    insertAndIdentify(d, model, s, assemblySpeed(p), "assembly motion stopped at t_span %.2f s, %.2f mm in", steps,
                      result);
    return result;
}

IdentifiedInsertion identifyInsertionAgain(const CellDevices& d, const snapid::Model& model,
                                           const IdentifiedInsertion& previous, const PoseOffset& correction,
                                           const RecoveryRunSettings& s,
                                           const std::function<void(const RecoveryStep&)>& onStep,
                                           const std::atomic<bool>* cancel) {
    Steps steps(d, onStep, cancel);
    IdentifiedInsertion result;
    result.offset = previous.offset;
    result.offset.dx_mm += correction.dx_mm;
    result.offset.dtheta_z_deg += correction.dtheta_z_deg;
    result.seed = previous.seed;
    steps.origin = {d.arm.tcpPose().position_mm.z(), previous.origin.t0_s, previous.origin.attempt + 1};
    // The plan's "insert again" step, stopped at t_span for the identification.
    MotionSpeed insertion = assemblySpeed(s.procedure);
    insertion.speed_mm_s = s.recovery.insertionSpeed_mm_s;
    insertAndIdentify(d, model, s, insertion, "insert again, stopped at t_span %.2f s, %.2f mm in", steps, result);
    return result;
}

double plannedInsertedDepth_mm(const IdentifiedInsertion& insertion, const snapid::RecoverySettings& recovery) {
    return std::clamp(insertion.depth_mm, 0.0, recovery.insertionDepth_mm);
}

RecoveryOrigin reachInsertionDepth(const CellDevices& d, const PoseOffset& offset, std::uint64_t seed,
                                   double depth_mm, const RecoveryRunSettings& s, const std::atomic<bool>* cancel) {
    const TrialProcedureSettings& p = s.procedure;
    TrialMotions motions(d.arm, cancel);
    motions.check();
    d.fixture.resetPart(seed);
    RecoveryOrigin origin{0.0, d.sensor.now_s()};
    motions.check();
    d.arm.moveToStartPose(offset, approachSpeed(p));
    origin.startZ_mm = d.arm.tcpPose().position_mm.z();
    motions.hold(p.settle_s);
    d.sensor.zero();
    if (depth_mm > 0.0) motions.relative(moveAlongXz(0.0, depth_mm), assemblySpeed(p), forceLimitStop(p));
    return origin;
}

PlanExecution executeRecoveryPlan(const CellDevices& d, const snapid::MotionPlan& plan, const RecoveryOrigin& origin,
                                  const RecoveryRunSettings& s, const std::function<void(const RecoveryStep&)>& onStep,
                                  const std::atomic<bool>* cancel) {
    Steps steps(d, onStep, cancel);
    steps.origin = origin;
    PlanExecution result;
    for (const snapid::MotionStep& step : plan.steps) {
        if (const SafetyEnvelope* envelope = safetyEnvelopeOf(d.arm)) {
            const SafetyVerdict v = envelope->checkRecoveryStep(step);
            if (!v.allowed) throw ArmError(v.reason + " (recovery step refused)");
        }
        checkWithinBounds(step, s.recovery);
        MoveEnd end = MoveEnd::Stopped;
        if (!(cancel && cancel->load())) {
            MotionSpeed speed;
            speed.speed_mm_s = step.speed_mm_s;
            if (step.kind == snapid::MotionKind::Continue || step.kind == snapid::MotionKind::Insert)
                speed.accel_mm_s2 = s.procedure.assemblyAccel_mm_s2;
            RelativeMove delta = moveAlongXz(step.dx_mm, step.dz_mm);
            delta.dtheta_z_deg = step.dthetaZ_deg;
            end = d.arm.moveRelative(delta, speed, forceLimitStop(s.procedure)).end;
        }
        RecoveryStep& done = steps.report(result.steps, RecoveryStepKind::Motion, step.description);
        done.motion = step;
        done.moveEnd = end;
        steps.publish(done);
        if (end == MoveEnd::Stopped) {
            result.end = PlanExecution::End::Stopped;
            return result;
        }
        if (step.kind == snapid::MotionKind::Shift) {
            result.correction.dx_mm += step.dx_mm;
            result.correction.dtheta_z_deg += step.dthetaZ_deg;
        }
    }
    // Only an insertion can seat the part; asking a real cell's fixture (the operator, perhaps)
    // after a retreat and a shift would be a question without an answer.
    const snapid::MotionKind last = plan.steps.empty() ? snapid::MotionKind::Retreat : plan.steps.back().kind;
    if (last != snapid::MotionKind::Continue && last != snapid::MotionKind::Insert) return result;
    d.arm.hold(s.procedure.recordMargin_s);
    result.seated = d.fixture.partSeated();
    const char* notSeated = last == snapid::MotionKind::Continue ? "not seated after continuing the insertion" : "not seated";
    steps.publish(steps.report(result.steps, RecoveryStepKind::Outcome, result.seated ? "seated" : notSeated));
    return result;
}

nlohmann::json recoveryStepJson(const RecoveryStep& s) {
    nlohmann::json j = {{"attempt", s.attempt},
                        {"kind", std::string(recoveryStepKey(s.kind))},
                        {"description", s.description},
                        {"depth_mm", s.depth_mm},
                        {"time_s", s.time_s}};
    if (s.state) j["state"] = *s.state;
    if (s.kind == RecoveryStepKind::Identify) j["uncertain"] = s.uncertain;
    if (s.moveEnd) j["move_end"] = std::string(moveEndKey(*s.moveEnd));
    if (s.motion)
        j["motion"] = {{"kind", std::string(snapid::motionKindKey(s.motion->kind))}, {"dx_mm", s.motion->dx_mm},
                       {"dz_mm", s.motion->dz_mm}, {"dtheta_z_deg", s.motion->dthetaZ_deg},
                       {"speed_mm_s", s.motion->speed_mm_s}};
    return j;
}

nlohmann::json decisionJson(const snapid::Decision& d) {
    nlohmann::json j = {{"state", d.state}, {"assembly_state", d.assemblyState}, {"uncertain", d.uncertain},
                        {"probed", d.probed}, {"probability", d.probability}, {"assembly", pathJson(d.assembly)}};
    if (d.chosenProbe) j["chosen_probe"] = std::string(snapid::phaseKey(*d.chosenProbe));
    if (d.probePx) j["probe_px"] = pathJson(*d.probePx);
    if (d.probeNx) j["probe_nx"] = pathJson(*d.probeNx);
    return j;
}

} // namespace snapid::cell
