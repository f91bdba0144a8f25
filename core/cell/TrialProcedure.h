// SPDX-License-Identifier: Apache-2.0
// The paper's trial procedure in the pieces that data collection (runTrial, CellTrial.h) and online
// identification (identifyInsertion, RecoveryExecution.h) share: its settings (approach, zero,
// assembly motion, optional probing, completion), the speeds and stops they give, and the motions
// both run, so that the probes recorded online are the probes the model was trained on.
#pragma once

#include "cell/ForceSensor.h"
#include "cell/RobotArm.h"
#include "cell/StateRule.h"
#include "method/Phase.h"
#include "method/Profile.h"

#include <atomic>
#include <functional>

namespace snapid::cell {

class TrialRecorder;

/// Where the completing insertion after probing starts.
enum class CompletionStart {
    /// Back to the start pose (the part lifts off, the compliance relaxes), then the whole insertion
    /// again: the outcome is the offset's own. Default: a part jammed on the rim is still pressed
    /// onto it after the 1 mm back-off, and the probing moves can drag it over its latch.
    StartPose,
    /// Straight on from where probing left the part (down the 1 mm back-off and onwards).
    ProbePose,
};

/// method.md "The cell and the task"; the defaults reproduce the paper's motion.
struct TrialProcedureSettings {
    bool probing = true;                  ///< record probe_px / probe_nx before completing
    double approachSpeed_mm_s = 20.0;
    double approachAccel_mm_s2 = 200.0;
    double settle_s = 0.2;                ///< rest at the start pose before zeroing
    double assemblyTravel_mm = 6.0;       ///< the assembly motion in +z
    double assemblySpeed_mm_s = 3.0;
    double assemblyAccel_mm_s2 = 30.0;
    double assemblyStop_s = 2.0;          ///< with probing: stop here (>= the largest t_span)
    double probeBackoff_mm = 1.0;         ///< -z before probing (probeBackoffTravel_mm below)
    /// > 0: the back-off adds the wrist compliance's axial compression at the stop (zeroed Fz /
    /// this stiffness) so that the part, not only the tool, rises by probeBackoff_mm. Default 0:
    /// the tool moves probeBackoff_mm, as the paper's robot does (docs/virtual-cell.md, "Probing").
    double backoffAxialStiffness_N_per_mm = 0.0;
    double maxBackoffCompensation_mm = 3.0; ///< cap of that addition (a force-limited jam: 150 N)
    double probeTravel_mm = 2.0;          ///< +-x per probing move
    double probeSpeed_mm_s = 2.0;         ///< 2 mm at 2 mm/s, 20 mm/s^2: 1.1 s per move
    double probeAccel_mm_s2 = 20.0;
    double probeRecord_s = 1.1;           ///< each probing phase covers at least this
    double recordMargin_s = 0.03;         ///< extra samples after each phase
    double completionTravel_mm = 3.5;     ///< the final +z move (or beyond the 6 mm without probing)
    CompletionStart completionStart = CompletionStart::StartPose;
    double forceLimit_N = 150.0;          ///< every contact move stops when the zeroed |F| reaches it
    StateDeadZone deadZone;
};

/// The speeds of a TrialProcedureSettings as MotionSpeed values.
MotionSpeed approachSpeed(const TrialProcedureSettings& s);
MotionSpeed assemblySpeed(const TrialProcedureSettings& s);
MotionSpeed probeSpeed(const TrialProcedureSettings& s);
/// Every contact move's stop: the zeroed |F| reaches forceLimit_N.
StopCondition forceLimitStop(const TrialProcedureSettings& s);

/// The tool's -z travel before probing: probeBackoff_mm (the paper's 1 mm) plus, when
/// backoffAxialStiffness_N_per_mm > 0, the axial compression of the wrist compliance at the
/// assembly stop (the zeroed Fz of `atStop` over that stiffness, at most maxBackoffCompensation_mm).
double probeBackoffTravel_mm(const TrialProcedureSettings& settings, const protocol::SensorSample& atStop);

/// A move of dx_mm in x and dz_mm in z (task frame), nothing else.
RelativeMove moveAlongXz(double dx_mm, double dz_mm);

/// The arm's motions of a trial, each checked first against `cancel`: a stop() from outside (a
/// cancelling GUI) or the cancel flag must not leave a trial whose phases were cut short looking
/// like a complete one. Throws snapid::Cancelled when `cancel` is set or a move ends Stopped.
class TrialMotions {
public:
    TrialMotions(RobotArm& arm, const std::atomic<bool>* cancel) : _arm(arm), _cancel(cancel) {}

    MoveReport relative(const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop = {});
    MoveReport toStart(const PoseOffset& offset, const MotionSpeed& speed);
    void hold(double seconds);
    void check() const;

private:
    RobotArm& _arm;
    const std::atomic<bool>* _cancel;
};

/// Told on the procedure's thread when a recorded phase starts, with its start on the sensor's
/// clock (ForceSensor::now_s()): live views mark each phase as it begins (CellDevices).
using PhaseStarted = std::function<void(snapid::Phase phase, double start_s)>;

/// A recorded motion: the profile, when it started and how the move ended.
struct RecordedMove {
    snapid::Profile profile;
    double start_s = 0.0; ///< ForceSensor::now_s() at the start of the move
    MoveEnd end = MoveEnd::Completed;
};

/// Records `delta` as one phase lasting at least `minimum_s` from its start (a move that `stop`'s
/// force limit ends earlier is held until then; one that its time limit ends is not held), plus
/// recordMargin_s of samples after the tool came to rest. The assembly motion stopped at
/// assemblyStop_s or at a model's t_span, each probing phase, the completing insertion. `started`
/// (when set) hears the phase's start as the recording begins.
RecordedMove recordMove(TrialMotions& motions, ForceSensor& sensor, TrialRecorder& recorder,
                        const RelativeMove& delta, const MotionSpeed& speed, const StopCondition& stop,
                        double minimum_s, const TrialProcedureSettings& settings,
                        const std::function<void(double start_s)>& started = {});

/// `started` told of `phase` (empty when `started` is): recordMove's announcement of a phase.
std::function<void(double start_s)> announcing(const PhaseStarted& started, snapid::Phase phase);

/// The two probing phases (docs/virtual-cell.md, "Probing").
struct ProbingPhases {
    snapid::Profile px; ///< probe_px
    snapid::Profile nx; ///< probe_nx
};

/// The probing from the assembly stop: back off (probeBackoffTravel_mm), +x recorded, back, -x
/// recorded, back; each recorded phase covers at least probeRecord_s plus recordMargin_s. The
/// arm ends backed off at the probing's centre. `started` hears each probing phase begin.
ProbingPhases runProbing(TrialMotions& motions, ForceSensor& sensor, TrialRecorder& recorder,
                         const TrialProcedureSettings& settings, const PhaseStarted& started = {});

} // namespace snapid::cell
