#include "cell/TrialProcedure.h"

#include <algorithm>

namespace snapid::cell {

namespace {

// Collects the samples of one phase: times relative to the phase's start, only samples stamped
// at or after it (so t >= 0 and strictly increasing despite the jitter).
class PhaseRecorder {
public:
    void start(double t0) {
        _t0 = t0;
        _profile = snapid::Profile{};
        _active = true;
    }
    snapid::Profile stop() {
        _active = false;
        return std::move(_profile);
    }
    void take(const SensorSample& s) {
        if (!_active || s.t_s < _t0) return;
        const double t = s.t_s - _t0;
        if (!_profile.t.empty() && t <= _profile.t.back()) return;
        _profile.t.push_back(t);
        for (int c = 0; c < 6; ++c) _profile.channels[c].push_back(s.wrench[c]);
    }

private:
    snapid::Profile _profile;
    double _t0 = 0.0;
    bool _active = false;
};

double maxFz(const snapid::Profile& p) {
    double m = 0.0;
    for (double v : p.channels[2]) m = std::max(m, v);
    return m;
}

// Records the phase of a move that must last at least `minimum_s` (the robot may stop early on
// the force limit: the sensor keeps streaming while it holds).
snapid::Profile recordMove(VirtualCellWorld& world, PhaseRecorder& recorder, const Eigen::Vector3d& delta,
                           const MoveOptions& options, double minimum_s, double margin_s) {
    const double t0 = world.time_s();
    recorder.start(t0);
    world.startRelativeMove(delta, options);
    world.advanceUntilStopped();
    const double elapsed = world.time_s() - t0;
    world.advance(std::max(0.0, minimum_s - elapsed) + margin_s);
    return recorder.stop();
}

} // namespace

SimulatedTrial runSnapTrial(VirtualCellWorld& world, const std::string& id, const PoseOffset& offset,
                            std::uint64_t seed, const TrialProcedureSettings& s) {
    PhaseRecorder recorder;
    double peakFz = 0.0;
    const auto previous = world.sampleCallback();
    world.setSampleCallback([&](const SensorSample& sample) {
        recorder.take(sample);
        peakFz = std::max(peakFz, sample.wrench[2]);
        if (previous) previous(sample);
    });
    struct Restore {
        VirtualCellWorld& world;
        VirtualCellWorld::SampleCallback callback;
        ~Restore() { world.setSampleCallback(callback); }
    } restore{world, previous};

    SimulatedTrial result;
    result.offset = offset;
    result.diagnostics.seed = seed;

    world.resetPart(seed);
    MoveOptions approach;
    approach.speed_mm_s = s.approachSpeed_mm_s;
    approach.accel_mm_s2 = s.approachAccel_mm_s2;
    world.moveToStartPose(offset, approach);
    world.dwell(s.settle_s);
    world.zeroSensor();
    peakFz = 0.0;

    MoveOptions assembly;
    assembly.speed_mm_s = s.assemblySpeed_mm_s;
    assembly.accel_mm_s2 = s.assemblyAccel_mm_s2;
    assembly.stopForce_N = s.forceLimit_N;
    const double assemblyStart = world.time_s();
    recorder.start(assemblyStart);
    if (s.probing) {
        world.startRelativeMove({0.0, 0.0, s.assemblyTravel_mm}, assembly);
        world.advance(s.assemblyStop_s);
        world.stopMotion();
        world.advanceUntilStopped();
    } else {
        world.startRelativeMove({0.0, 0.0, s.assemblyTravel_mm + s.completionTravel_mm}, assembly);
        world.advanceUntilStopped();
    }
    world.advance(s.recordMargin_s);
    snapid::Profile assemblyProfile = recorder.stop();
    result.diagnostics.assemblyPeakFz_N = maxFz(assemblyProfile);
    result.trial.phases[snapid::Phase::Assembly] = std::move(assemblyProfile);

    if (s.probing) {
        MoveOptions probe;
        probe.speed_mm_s = s.probeSpeed_mm_s;
        probe.accel_mm_s2 = s.probeAccel_mm_s2;
        probe.stopForce_N = s.forceLimit_N;
        world.moveRelative({0.0, 0.0, -s.probeBackoff_mm}, probe);
        result.trial.phases[snapid::Phase::ProbePx] =
            recordMove(world, recorder, {s.probeTravel_mm, 0.0, 0.0}, probe, s.probeRecord_s, s.recordMargin_s);
        world.moveRelative({-s.probeTravel_mm, 0.0, 0.0}, probe);
        result.trial.phases[snapid::Phase::ProbeNx] =
            recordMove(world, recorder, {-s.probeTravel_mm, 0.0, 0.0}, probe, s.probeRecord_s, s.recordMargin_s);
        world.moveRelative({s.probeTravel_mm, 0.0, 0.0}, probe);

        double travel_mm = s.probeBackoff_mm + s.completionTravel_mm;
        if (s.completionStart == CompletionStart::StartPose) {
            world.moveToStartPose(offset, approach);
            world.dwell(s.settle_s);
            travel_mm = s.assemblyTravel_mm + s.completionTravel_mm;
        }
        recorder.start(world.time_s());
        const MoveResult completion = world.moveRelative({0.0, 0.0, travel_mm}, assembly);
        world.advance(s.recordMargin_s);
        result.diagnostics.completion = recorder.stop();
        result.diagnostics.completionStoppedOnForce = completion.stoppedOnForce;
    }

    TrialDiagnostics& d = result.diagnostics;
    d.peakFz_N = peakFz;
    d.snapped = world.allHooksSnapped();
    d.seated = world.seated();
    d.jammed = world.jammedSinceReset();
    if (world.firstContactTime_s()) d.firstContact_s = *world.firstContactTime_s() - assemblyStart;
    if (world.snapTime_s()) d.snap_s = *world.snapTime_s() - assemblyStart;
    d.finalHooks = world.hookStates();

    snapid::Trial& trial = result.trial;
    trial.id = id;
    trial.offset = snapid::Offset{offset.dx_mm, offset.dtheta_z_deg};
    trial.outcome = d.seated ? "success" : "failure";
    trial.state = labelState(*trial.offset, d.seated, s.deadZone);
    return result;
}

} // namespace snapid::cell
