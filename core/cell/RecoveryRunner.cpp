#include "cell/RecoveryRunner.h"

#include "cell/SafeRobotArm.h"
#include "cell/TrialRecorder.h"
#include "method/Error.h"
#include "method/State.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace snapid::cell {

snapid::RecoverySettings cellRecoverySettings(const TrialProcedureSettings& procedure) {
    snapid::RecoverySettings s;
    s.insertionDepth_mm = procedure.assemblyTravel_mm + procedure.completionTravel_mm;
    s.insertionSpeed_mm_s = procedure.assemblySpeed_mm_s;
    return s;
}

std::string_view recoveryStepKey(RecoveryStepKind kind) {
    switch (kind) {
    case RecoveryStepKind::Reset: return "reset";
    case RecoveryStepKind::Approach: return "approach";
    case RecoveryStepKind::Assembly: return "assembly";
    case RecoveryStepKind::Identify: return "identify";
    case RecoveryStepKind::Probe: return "probe";
    case RecoveryStepKind::Decide: return "decide";
    case RecoveryStepKind::Motion: return "motion";
    case RecoveryStepKind::Outcome: return "outcome";
    }
    return "reset";
}

namespace {

std::string format(const char* fmt, double a = 0.0, double b = 0.0, double c = 0.0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, fmt, a, b, c);
    return buf;
}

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

class Run {
public:
    Run(const CellDevices& d, const snapid::Model& m, const RecoveryRunSettings& s,
        const std::function<void(const RecoveryStep&)>& onStep, const std::atomic<bool>* cancel)
        : _d(d), _model(m), _s(s), _onStep(onStep), _cancel(cancel), _recorder(d.sensor) {}

    RecoveryRun run(const PoseOffset& offset, std::uint64_t seed);

private:
    void check() const {
        if (_cancel && _cancel->load()) throw snapid::Cancelled();
    }
    MoveReport move(const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop) {
        check();
        const MoveReport r = _d.arm.moveRelative(delta, speed, stop);
        if (r.end == MoveEnd::Stopped) throw snapid::Cancelled();
        return r;
    }
    void hold(double seconds) {
        check();
        _d.arm.hold(seconds);
    }
    double depth() const { return _d.arm.tcpPose().position_mm.z() - _startZ_mm; }
    RecoveryStep& report(RecoveryStepKind kind, std::string description) {
        RecoveryStep step;
        step.attempt = _attempt;
        step.kind = kind;
        step.description = std::move(description);
        step.depth_mm = depth();
        step.time_s = _d.sensor.now_s() - _t0;
        _result.steps.push_back(std::move(step));
        return _result.steps.back();
    }
    void publish() {
        if (_onStep) _onStep(_result.steps.back());
    }
    snapid::Profile recordInsertion(double travel_mm, const MotionSpeed& speed, double tSpan_s, MoveEnd& end);
    snapid::Profile recordProbe(double dx_mm);
    MoveReport execute(const snapid::MotionStep& step);

    const CellDevices& _d;
    const snapid::Model& _model;
    const RecoveryRunSettings& _s;
    const std::function<void(const RecoveryStep&)>& _onStep;
    const std::atomic<bool>* _cancel;
    TrialRecorder _recorder;
    RecoveryRun _result;
    int _attempt = 1;
    double _startZ_mm = 0.0;
    double _t0 = 0.0;
};

StopCondition forceLimit(const TrialProcedureSettings& p) {
    StopCondition s;
    s.force_N = p.forceLimit_N;
    return s;
}

RelativeMove along(double dx_mm, double dz_mm) {
    RelativeMove m;
    m.dx_mm = dx_mm;
    m.dz_mm = dz_mm;
    return m;
}

snapid::Profile Run::recordInsertion(double travel_mm, const MotionSpeed& speed, double tSpan_s, MoveEnd& end) {
    StopCondition stop = forceLimit(_s.procedure);
    stop.maxDuration_s = tSpan_s;
    const double t0 = _d.sensor.now_s();
    _recorder.start(t0);
    end = move(along(0.0, travel_mm), speed, stop).end;
    // The profile must cover t_span even when the force limit stopped the move earlier.
    const double remaining = end == MoveEnd::TimeLimit ? 0.0 : std::max(0.0, tSpan_s - (_d.sensor.now_s() - t0));
    hold(remaining + _s.procedure.recordMargin_s);
    return _recorder.stop();
}

snapid::Profile Run::recordProbe(double dx_mm) {
    const TrialProcedureSettings& p = _s.procedure;
    const double t0 = _d.sensor.now_s();
    _recorder.start(t0);
    move(along(dx_mm, 0.0), probeSpeed(p), forceLimit(p));
    hold(std::max(0.0, p.probeRecord_s - (_d.sensor.now_s() - t0)) + p.recordMargin_s);
    return _recorder.stop();
}

MoveReport Run::execute(const snapid::MotionStep& step) {
    if (const SafetyEnvelope* envelope = safetyEnvelopeOf(_d.arm)) {
        const SafetyVerdict v = envelope->checkRecoveryStep(step);
        if (!v.allowed) throw ArmError(v.reason + " (recovery step refused)");
    }
    checkWithinBounds(step, _s.recovery);
    MotionSpeed speed;
    speed.speed_mm_s = step.speed_mm_s;
    if (step.kind == snapid::MotionKind::Continue || step.kind == snapid::MotionKind::Insert)
        speed.accel_mm_s2 = _s.procedure.assemblyAccel_mm_s2;
    RelativeMove delta = along(step.dx_mm, step.dz_mm);
    delta.dtheta_z_deg = step.dthetaZ_deg;
    return move(delta, speed, forceLimit(_s.procedure));
}

RecoveryRun Run::run(const PoseOffset& offset, std::uint64_t seed) {
    const TrialProcedureSettings& p = _s.procedure;
    // Before any motion: a run allowed more corrections than the safety envelope is refused.
    if (const SafetyEnvelope* envelope = safetyEnvelopeOf(_d.arm)) {
        const SafetyVerdict v = envelope->checkRetries(_s.recovery.maxRetries);
        if (!v.allowed) throw ArmError(v.reason + " (recovery refused)");
    }
    const snapid::PhaseModel* assemblyModel = _model.phase(snapid::Phase::Assembly);
    if (!assemblyModel) throw snapid::DataError("recovery: the model has no assembly tree");
    const double tSpan = assemblyModel->tSpanSeconds;
    const bool canProbe = _s.probeWhenUncertain && _model.hasProbing();
    const int attempts = 1 + std::max(0, _s.recovery.maxRetries);
    _result.offset = offset;
    _result.finalOffset = offset;

    check();
    _d.fixture.resetPart(seed);
    _t0 = _d.sensor.now_s();
    _startZ_mm = _d.arm.tcpPose().position_mm.z();
    report(RecoveryStepKind::Reset, "new part in the gripper");
    publish();
    check();
    _d.arm.moveToStartPose(offset, approachSpeed(p));
    _startZ_mm = _d.arm.tcpPose().position_mm.z();
    report(RecoveryStepKind::Approach, format("start pose with offset dx %+.2f mm, dtheta_z %+.2f deg", offset.dx_mm,
                                              offset.dtheta_z_deg));
    publish();

    for (_attempt = 1; _attempt <= attempts; ++_attempt) {
        _startZ_mm = _d.arm.tcpPose().position_mm.z();
        hold(p.settle_s);
        _d.sensor.zero();

        // The insertion over the whole depth, stopped at t_span for the identification; after a
        // correction it is the plan's "insert again" step.
        MotionSpeed insertion = assemblySpeed(p);
        if (_attempt > 1) insertion.speed_mm_s = _s.recovery.insertionSpeed_mm_s;
        MoveEnd end = MoveEnd::Completed;
        const snapid::Profile assembly = recordInsertion(_s.recovery.insertionDepth_mm, insertion, tSpan, end);
        report(RecoveryStepKind::Assembly,
               format(_attempt == 1 ? "assembly motion stopped at t_span %.2f s, %.2f mm in"
                                    : "insert again, stopped at t_span %.2f s, %.2f mm in",
                      tSpan, depth()))
            .moveEnd = end;
        publish();

        const snapid::PhasePath path =
            snapid::identifyPhase(*assemblyModel, assembly, "attempt " + std::to_string(_attempt) + " assembly");
        const bool uncertain = path.uncertain(_s.identify);
        {
            RecoveryStep& step = report(RecoveryStepKind::Identify,
                                        format("assembly tree: state %.0f", path.state) +
                                            (uncertain ? " (uncertain)" : " (certain)"));
            step.state = path.state;
            step.uncertain = uncertain;
            publish();
        }

        std::optional<snapid::PhasePath> px, nx;
        if (uncertain && canProbe) {
            move(along(0.0, -probeBackoffTravel_mm(p, _d.sensor.lastSample())), probeSpeed(p), forceLimit(p));
            const snapid::Profile pxProfile = recordProbe(p.probeTravel_mm);
            move(along(-p.probeTravel_mm, 0.0), probeSpeed(p), forceLimit(p));
            const snapid::Profile nxProfile = recordProbe(-p.probeTravel_mm);
            move(along(p.probeTravel_mm, 0.0), probeSpeed(p), forceLimit(p));
            const std::string where = "attempt " + std::to_string(_attempt) + " ";
            px = snapid::identifyPhase(*_model.phase(snapid::Phase::ProbePx), pxProfile, where + "probe_px");
            nx = snapid::identifyPhase(*_model.phase(snapid::Phase::ProbeNx), nxProfile, where + "probe_nx");
            report(RecoveryStepKind::Probe, format("probing: +x tree state %.0f, -x tree state %.0f", px->state, nx->state));
            publish();
        }
        const snapid::Decision decision = snapid::decide(path, px, nx, _s.identify);
        _result.decisions.push_back(decision);
        {
            std::string how = decision.probed ? " after probing" : (uncertain ? " (uncertain, no probing model)" : "");
            RecoveryStep& step = report(RecoveryStepKind::Decide, format("identified state %.0f", decision.state) + how);
            step.state = decision.state;
            publish();
        }

        const double inserted = std::clamp(depth(), 0.0, _s.recovery.insertionDepth_mm);
        const snapid::MotionPlan plan = snapid::planRecovery(decision.state, inserted, _s.recovery);
        if (decision.state == snapid::kSuccessState) {
            const MoveReport r = execute(plan.steps.front());
            hold(p.recordMargin_s);
            RecoveryStep& step = report(RecoveryStepKind::Motion, plan.steps.front().description);
            step.motion = plan.steps.front();
            step.moveEnd = r.end;
            publish();
            _result.attempts = _attempt;
            _result.seated = _d.fixture.partSeated();
            report(RecoveryStepKind::Outcome, _result.seated ? "seated" : "not seated after continuing the insertion");
            publish();
            return _result;
        }
        const bool last = _attempt == attempts;
        for (const snapid::MotionStep& s : plan.steps) {
            if (s.kind == snapid::MotionKind::Insert) break; // the next attempt's insertion
            if (last && s.kind == snapid::MotionKind::Shift) break;
            const MoveReport r = execute(s);
            if (s.kind == snapid::MotionKind::Shift) {
                _result.finalOffset.dx_mm += s.dx_mm;
                _result.finalOffset.dtheta_z_deg += s.dthetaZ_deg;
            }
            RecoveryStep& step = report(RecoveryStepKind::Motion, s.description);
            step.motion = s;
            step.moveEnd = r.end;
            publish();
        }
        if (last) {
            _result.attempts = _attempt;
            _result.seated = _d.fixture.partSeated();
            report(RecoveryStepKind::Outcome, _result.seated ? "seated" : "not seated: no retries left");
            publish();
            return _result;
        }
    }
    return _result; // not reached: the last attempt returns
}

nlohmann::json pathJson(const snapid::PhasePath& path) {
    nlohmann::json visits = nlohmann::json::array();
    for (const auto& v : path.visits)
        visits.push_back({{"node", v.nodeId}, {"component", v.component}, {"score", v.score},
                          {"probability", v.probability}, {"accuracy", v.accuracy}});
    return {{"phase", std::string(snapid::phaseKey(path.phase))}, {"state", path.state}, {"visits", visits}};
}

nlohmann::json offsetJson(const PoseOffset& o) { return {{"dx_mm", o.dx_mm}, {"dtheta_z_deg", o.dtheta_z_deg}}; }

} // namespace

RecoveryRun runRecovery(const CellDevices& devices, const snapid::Model& model, const PoseOffset& offset,
                        std::uint64_t seed, const RecoveryRunSettings& settings,
                        const std::function<void(const RecoveryStep&)>& onStep, const std::atomic<bool>* cancel) {
    Run run(devices, model, settings, onStep, cancel);
    return run.run(offset, seed);
}

nlohmann::json recoveryRunJson(const RecoveryRun& run) {
    nlohmann::json steps = nlohmann::json::array();
    for (const auto& s : run.steps) {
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
        steps.push_back(std::move(j));
    }
    nlohmann::json decisions = nlohmann::json::array();
    for (const auto& d : run.decisions) {
        nlohmann::json j = {{"state", d.state}, {"assembly_state", d.assemblyState}, {"uncertain", d.uncertain},
                            {"probed", d.probed}, {"assembly", pathJson(d.assembly)}};
        if (d.chosenProbe) j["chosen_probe"] = std::string(snapid::phaseKey(*d.chosenProbe));
        if (d.probePx) j["probe_px"] = pathJson(*d.probePx);
        if (d.probeNx) j["probe_nx"] = pathJson(*d.probeNx);
        decisions.push_back(std::move(j));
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
