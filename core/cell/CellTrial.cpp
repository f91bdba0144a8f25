#include "cell/CellTrial.h"

#include "cell/TrialRecorder.h"
#include "method/Error.h"

#include <algorithm>

namespace snapid::cell {

MotionSpeed approachSpeed(const TrialProcedureSettings& s) {
    MotionSpeed m;
    m.speed_mm_s = s.approachSpeed_mm_s;
    m.accel_mm_s2 = s.approachAccel_mm_s2;
    return m;
}

MotionSpeed assemblySpeed(const TrialProcedureSettings& s) {
    MotionSpeed m;
    m.speed_mm_s = s.assemblySpeed_mm_s;
    m.accel_mm_s2 = s.assemblyAccel_mm_s2;
    return m;
}

MotionSpeed probeSpeed(const TrialProcedureSettings& s) {
    MotionSpeed m;
    m.speed_mm_s = s.probeSpeed_mm_s;
    m.accel_mm_s2 = s.probeAccel_mm_s2;
    return m;
}

double probeBackoffTravel_mm(const TrialProcedureSettings& s, const SensorSample& atStop) {
    // The paper moves the male part 1 mm up. Through this cell's soft axial chain (40 N/mm) a 1 mm
    // tool move leaves a jam stopped at 60 N pressed on its ridges (+20 N) and a good part's hooks
    // in their latches (-10 N): the probe reads that residual contact, a clean success/failure
    // label. Adding the compression lifts the part by the full 1 mm, but also lifts the jams off
    // the ridges that carry the error's sign (docs/virtual-cell.md, "Probing"): off by default.
    const double compression_mm =
        s.backoffAxialStiffness_N_per_mm > 0.0 ? std::max(0.0, atStop.wrench[2]) / s.backoffAxialStiffness_N_per_mm : 0.0;
    return s.probeBackoff_mm + std::min(compression_mm, s.maxBackoffCompensation_mm);
}

namespace {

double maxFz(const snapid::Profile& p) {
    double m = 0.0;
    for (double v : p.channels[2]) m = std::max(m, v);
    return m;
}

// Every motion of a trial goes through here: a stop() from outside (a cancelling GUI) or the
// cancel flag must not leave a trial whose phases were cut short looking like a complete one.
class Motions {
public:
    Motions(RobotArm& arm, const std::atomic<bool>* cancel) : _arm(arm), _cancel(cancel) {}

    MoveReport relative(const RelativeMove& d, const MotionSpeed& speed, const StopCondition& stop = {}) {
        check();
        return checked(_arm.moveRelative(d, speed, stop));
    }
    MoveReport toStart(const PoseOffset& offset, const MotionSpeed& speed) {
        check();
        return checked(_arm.moveToStartPose(offset, speed));
    }
    void hold(double seconds) {
        check();
        _arm.hold(seconds);
    }
    void check() const {
        if (_cancel && _cancel->load()) throw snapid::Cancelled();
    }

private:
    MoveReport checked(const MoveReport& r) const {
        if (r.end == MoveEnd::Stopped) throw snapid::Cancelled();
        return r;
    }
    RobotArm& _arm;
    const std::atomic<bool>* _cancel;
};

RelativeMove along(double dx_mm, double dz_mm) {
    RelativeMove m;
    m.dx_mm = dx_mm;
    m.dz_mm = dz_mm;
    return m;
}

// A phase that lasts at least `minimum_s` from its start even when the move stops early (force
// limit), plus `margin_s` of samples after the tool came to rest.
snapid::Profile recordMove(Motions& motions, ForceSensor& sensor, TrialRecorder& recorder,
                           const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop,
                           double minimum_s, double margin_s) {
    const double t0 = sensor.now_s();
    recorder.start(t0);
    motions.relative(delta, speed, stop);
    const double elapsed = sensor.now_s() - t0;
    motions.hold(std::max(0.0, minimum_s - elapsed) + margin_s);
    return recorder.stop();
}

} // namespace

RecordedTrial runTrial(const CellDevices& devices, const std::string& id, const PoseOffset& offset,
                       std::uint64_t seed, const TrialProcedureSettings& s, const std::atomic<bool>* cancel) {
    Motions motions(devices.arm, cancel);
    motions.check();
    TrialRecorder recorder(devices.sensor);
    RecordedTrial result;
    result.offset = offset;
    result.seed = seed;

    devices.fixture.resetPart(seed);
    motions.toStart(offset, approachSpeed(s));
    motions.hold(s.settle_s);
    devices.sensor.zero();
    recorder.resetPeak();

    StopCondition forceLimit;
    forceLimit.force_N = s.forceLimit_N;
    const MotionSpeed insertion = assemblySpeed(s);
    snapid::Profile assembly;
    if (s.probing) {
        // Stopped at assemblyStop_s (>= the largest t_span), before the snap-through.
        StopCondition timed = forceLimit;
        timed.maxDuration_s = s.assemblyStop_s;
        const double t0 = devices.sensor.now_s();
        result.assemblyStart_s = t0;
        recorder.start(t0);
        const MoveReport r = motions.relative(along(0.0, s.assemblyTravel_mm), insertion, timed);
        // A move stopped by the force limit before assemblyStop_s is held until then.
        const double remaining = r.end == MoveEnd::TimeLimit ? 0.0 : std::max(0.0, s.assemblyStop_s - (devices.sensor.now_s() - t0));
        if (remaining > 0.0) motions.hold(remaining);
        motions.hold(s.recordMargin_s);
        assembly = recorder.stop();
    } else {
        result.assemblyStart_s = devices.sensor.now_s();
        recorder.start(result.assemblyStart_s);
        motions.relative(along(0.0, s.assemblyTravel_mm + s.completionTravel_mm), insertion, forceLimit);
        motions.hold(s.recordMargin_s);
        assembly = recorder.stop();
    }
    result.assemblyPeakFz_N = maxFz(assembly);
    result.trial.phases[snapid::Phase::Assembly] = std::move(assembly);

    if (s.probing) {
        const MotionSpeed probe = probeSpeed(s);
        motions.relative(along(0.0, -probeBackoffTravel_mm(s, devices.sensor.lastSample())), probe, forceLimit);
        result.trial.phases[snapid::Phase::ProbePx] =
            recordMove(motions, devices.sensor, recorder, along(s.probeTravel_mm, 0.0), probe, forceLimit,
                       s.probeRecord_s, s.recordMargin_s);
        motions.relative(along(-s.probeTravel_mm, 0.0), probe, forceLimit);
        result.trial.phases[snapid::Phase::ProbeNx] =
            recordMove(motions, devices.sensor, recorder, along(-s.probeTravel_mm, 0.0), probe, forceLimit,
                       s.probeRecord_s, s.recordMargin_s);
        motions.relative(along(s.probeTravel_mm, 0.0), probe, forceLimit);

        double travel_mm = s.probeBackoff_mm + s.completionTravel_mm;
        if (s.completionStart == CompletionStart::StartPose) {
            motions.toStart(offset, approachSpeed(s));
            motions.hold(s.settle_s);
            travel_mm = s.assemblyTravel_mm + s.completionTravel_mm;
        }
        recorder.start(devices.sensor.now_s());
        const MoveReport completion = motions.relative(along(0.0, travel_mm), insertion, forceLimit);
        motions.hold(s.recordMargin_s);
        result.completion = recorder.stop();
        result.completionStoppedOnForce = completion.end == MoveEnd::ForceLimit;
    }

    result.peakFz_N = recorder.peakFz_N();
    result.seated = devices.fixture.partSeated();
    snapid::Trial& trial = result.trial;
    trial.id = id;
    trial.offset = snapid::Offset{offset.dx_mm, offset.dtheta_z_deg};
    trial.outcome = result.seated ? "success" : "failure";
    trial.state = labelState(*trial.offset, result.seated, s.deadZone);
    return result;
}

} // namespace snapid::cell
