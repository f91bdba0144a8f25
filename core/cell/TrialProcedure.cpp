// SPDX-License-Identifier: Apache-2.0
#include "cell/TrialProcedure.h"

#include "cell/TrialRecorder.h"
#include "method/Error.h"

#include <algorithm>

namespace snapid::cell {

namespace {

MotionSpeed motionSpeed(double speed_mm_s, double accel_mm_s2) {
    MotionSpeed m;
    m.speed_mm_s = speed_mm_s;
    m.accel_mm_s2 = accel_mm_s2;
    return m;
}

} // namespace

MotionSpeed approachSpeed(const TrialProcedureSettings& s) {
    return motionSpeed(s.approachSpeed_mm_s, s.approachAccel_mm_s2);
}

MotionSpeed assemblySpeed(const TrialProcedureSettings& s) {
    return motionSpeed(s.assemblySpeed_mm_s, s.assemblyAccel_mm_s2);
}

MotionSpeed probeSpeed(const TrialProcedureSettings& s) { return motionSpeed(s.probeSpeed_mm_s, s.probeAccel_mm_s2); }

StopCondition forceLimitStop(const TrialProcedureSettings& s) {
    StopCondition stop;
    stop.force_N = s.forceLimit_N;
    return stop;
}

double probeBackoffTravel_mm(const TrialProcedureSettings& s, const protocol::SensorSample& atStop) {
    // The paper moves the male part 1 mm up. Through this cell's soft axial chain (40 N/mm) a 1 mm
    // tool move leaves a jam stopped at 60 N pressed on its ridges (+20 N) and a good part's hooks
    // in their latches (-10 N): the probe reads that residual contact, a clean success/failure
    // label. Adding the compression lifts the part by the full 1 mm, but also lifts the jams off
    // the ridges that carry the error's sign (docs/virtual-cell.md, "Probing"): off by default.
    const double compression_mm =
        s.backoffAxialStiffness_N_per_mm > 0.0 ? std::max(0.0, atStop.wrench[2]) / s.backoffAxialStiffness_N_per_mm : 0.0;
    return s.probeBackoff_mm + std::min(compression_mm, s.maxBackoffCompensation_mm);
}

RelativeMove moveAlongXz(double dx_mm, double dz_mm) {
    RelativeMove m;
    m.dx_mm = dx_mm;
    m.dz_mm = dz_mm;
    return m;
}

MoveReport TrialMotions::relative(const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop) {
    check();
    const MoveReport r = _arm.moveRelative(delta, speed, stop);
    if (r.end == MoveEnd::Stopped) throw snapid::Cancelled();
    return r;
}

MoveReport TrialMotions::toStart(const PoseOffset& offset, const MotionSpeed& speed) {
    check();
    const MoveReport r = _arm.moveToStartPose(offset, speed);
    if (r.end == MoveEnd::Stopped) throw snapid::Cancelled();
    return r;
}

void TrialMotions::hold(double seconds) {
    check();
    _arm.hold(seconds);
}

void TrialMotions::check() const {
    if (_cancel && _cancel->load()) throw snapid::Cancelled();
}

RecordedMove recordMove(TrialMotions& motions, ForceSensor& sensor, TrialRecorder& recorder,
                        const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop,
                        double minimum_s, const TrialProcedureSettings& s,
                        const std::function<void(double start_s)>& started) {
    RecordedMove r;
    r.start_s = sensor.now_s();
    recorder.start(r.start_s);
    if (started) started(r.start_s);
    r.end = motions.relative(delta, speed, stop).end;
    const double remaining =
        r.end == MoveEnd::TimeLimit ? 0.0 : std::max(0.0, minimum_s - (sensor.now_s() - r.start_s));
    motions.hold(remaining + s.recordMargin_s);
    r.profile = recorder.stop();
    return r;
}

std::function<void(double start_s)> announcing(const PhaseStarted& started, snapid::Phase phase) {
    if (!started) return {};
    return [&started, phase](double start_s) { started(phase, start_s); };
}

ProbingPhases runProbing(TrialMotions& motions, ForceSensor& sensor, TrialRecorder& recorder,
                         const TrialProcedureSettings& s, const PhaseStarted& started) {
    const MotionSpeed probe = probeSpeed(s);
    const StopCondition forceLimit = forceLimitStop(s);
    const auto probeMove = [&](double dx_mm, snapid::Phase phase) {
        return recordMove(motions, sensor, recorder, moveAlongXz(dx_mm, 0.0), probe, forceLimit, s.probeRecord_s, s,
                          announcing(started, phase))
            .profile;
    };
    ProbingPhases phases;
    motions.relative(moveAlongXz(0.0, -probeBackoffTravel_mm(s, sensor.lastSample())), probe, forceLimit);
    phases.px = probeMove(s.probeTravel_mm, snapid::Phase::ProbePx);
    motions.relative(moveAlongXz(-s.probeTravel_mm, 0.0), probe, forceLimit);
    phases.nx = probeMove(-s.probeTravel_mm, snapid::Phase::ProbeNx);
    motions.relative(moveAlongXz(s.probeTravel_mm, 0.0), probe, forceLimit);
    return phases;
}

} // namespace snapid::cell
