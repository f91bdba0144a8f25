// SPDX-License-Identifier: Apache-2.0
#include "cell/CellTrial.h"

#include "cell/TrialRecorder.h"
#include "method/Error.h"

#include <algorithm>

namespace snapid::cell {

namespace {

double maxFz(const snapid::Profile& p) {
    double m = 0.0;
    for (double v : p.channels[2]) m = std::max(m, v);
    return m;
}

} // namespace

RecordedTrial runTrial(const CellDevices& devices, const std::string& id, const PoseOffset& offset,
                       std::uint64_t seed, const TrialProcedureSettings& s, const std::atomic<bool>* cancel) {
    TrialMotions motions(devices.arm, cancel);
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

    const StopCondition forceLimit = forceLimitStop(s);
    const MotionSpeed insertion = assemblySpeed(s);
    // With probing stopped at assemblyStop_s (>= the largest t_span), before the snap-through;
    // without, to the end of the insertion.
    StopCondition assemblyStop = forceLimit;
    double assemblyTravel_mm = s.assemblyTravel_mm + s.completionTravel_mm;
    double assemblyMinimum_s = 0.0;
    if (s.probing) {
        assemblyStop.maxDuration_s = s.assemblyStop_s;
        assemblyTravel_mm = s.assemblyTravel_mm;
        assemblyMinimum_s = s.assemblyStop_s;
    }
    RecordedMove assembly = recordMove(motions, devices.sensor, recorder, moveAlongXz(0.0, assemblyTravel_mm),
                                       insertion, assemblyStop, assemblyMinimum_s, s,
                                       announcing(devices.phaseStarted, snapid::Phase::Assembly));
    result.assemblyStart_s = assembly.start_s;
    result.assemblyPeakFz_N = maxFz(assembly.profile);
    result.trial.phases[snapid::Phase::Assembly] = std::move(assembly.profile);

    if (s.probing) {
        ProbingPhases probes = runProbing(motions, devices.sensor, recorder, s, devices.phaseStarted);
        result.trial.phases[snapid::Phase::ProbePx] = std::move(probes.px);
        result.trial.phases[snapid::Phase::ProbeNx] = std::move(probes.nx);

        double travel_mm = s.probeBackoff_mm + s.completionTravel_mm;
        if (s.completionStart == CompletionStart::StartPose) {
            motions.toStart(offset, approachSpeed(s));
            motions.hold(s.settle_s);
            travel_mm = s.assemblyTravel_mm + s.completionTravel_mm;
        }
        RecordedMove completion =
            recordMove(motions, devices.sensor, recorder, moveAlongXz(0.0, travel_mm), insertion, forceLimit, 0.0, s);
        result.completion = std::move(completion.profile);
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
