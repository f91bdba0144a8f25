// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/PlanGuard.h"

#include "cell/SafeRobotArm.h"
#include "method/Error.h"

#include <QCoreApplication>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace snapid::studio::run {

QString planPoseRefusal(const QString& runId, const snapid::cell::TaskPose& decision, const snapid::cell::TaskPose& now) {
    const double distance_mm = (now.position_mm - decision.position_mm).norm();
    const double angle_deg = Eigen::AngleAxisd(now.rotation * decision.rotation.transpose()).angle() * 180.0 / M_PI;
    if (distance_mm <= kPlanPoseTolerance_mm && angle_deg <= kPlanPoseTolerance_deg) return {};
    return QCoreApplication::translate("snapid::studio::run::RunPanel",
                                       "Refused, nothing moved: the arm is %1 mm and %2° from where run %3 was identified "
                                       "(tolerance %4 mm, %5°), so its plan would not start where it was made. Run a new "
                                       "insertion.")
        .arg(distance_mm, 0, 'f', 2)
        .arg(angle_deg, 0, 'f', 2)
        .arg(runId)
        .arg(kPlanPoseTolerance_mm)
        .arg(kPlanPoseTolerance_deg);
}

namespace {

/// The run as far as `reported` went (the interrupted step last), ended by Stop.
snapid::cell::RecoveryRun stoppedRun(const snapid::cell::IdentifiedInsertion& insertion,
                                     std::vector<snapid::cell::RecoveryStep> reported) {
    snapid::cell::RecoveryRun stopped;
    stopped.end = snapid::cell::PlanExecution::End::Stopped;
    stopped.offset = insertion.offset;
    stopped.finalOffset = insertion.offset;
    stopped.decisions.push_back(insertion.decision);
    stopped.attempts = 1;
    for (const auto& step : reported) {
        stopped.attempts = std::max(stopped.attempts, step.attempt);
        if (step.motion && step.motion->kind == snapid::MotionKind::Shift) {
            stopped.finalOffset.dx_mm += step.motion->dx_mm;
            stopped.finalOffset.dtheta_z_deg += step.motion->dthetaZ_deg;
        }
    }
    stopped.steps = std::move(reported);
    return stopped;
}

} // namespace

snapid::cell::RecoveryRun recoverUntilStopped(const snapid::cell::CellDevices& devices, const snapid::Model& model,
                                              const snapid::cell::IdentifiedInsertion& insertion,
                                              const snapid::cell::RecoveryRunSettings& settings,
                                              const std::function<void(const snapid::cell::RecoveryStep&)>& onStep,
                                              const std::atomic<bool>& cancel) {
    std::vector<snapid::cell::RecoveryStep> reported;
    const auto record = [&](const snapid::cell::RecoveryStep& step) {
        reported.push_back(step);
        if (onStep) onStep(step);
    };
    std::string why;
    try {
        return snapid::cell::recoverFrom(devices, model, insertion, settings, record, &cancel);
    } catch (const snapid::cell::SafetyStop& stop) {
        if (!cancel) throw; // a fault, not the user's Stop
        why = stop.what();
    } catch (const snapid::Cancelled& stop) {
        why = stop.what();
    }
    snapid::cell::RecoveryOrigin origin = insertion.origin;
    if (!reported.empty()) origin.attempt = reported.back().attempt;
    auto interrupted = snapid::cell::recoveryStepNow(devices, origin, snapid::cell::RecoveryStepKind::Motion, why);
    interrupted.moveEnd = snapid::cell::MoveEnd::Stopped;
    record(interrupted);
    return stoppedRun(insertion, std::move(reported));
}

} // namespace snapid::studio::run
