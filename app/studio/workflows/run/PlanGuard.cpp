// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/PlanGuard.h"

#include "cell/SafeRobotArm.h"

#include <QCoreApplication>

#include <Eigen/Geometry>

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

snapid::cell::PlanExecution executeUntilStopped(const snapid::cell::CellDevices& devices, const snapid::MotionPlan& plan,
                                                const snapid::cell::RecoveryOrigin& origin,
                                                const snapid::cell::RecoveryRunSettings& settings,
                                                const std::function<void(const snapid::cell::RecoveryStep&)>& onStep,
                                                const std::atomic<bool>& cancel) {
    std::vector<snapid::cell::RecoveryStep> reported;
    const auto record = [&](const snapid::cell::RecoveryStep& step) {
        reported.push_back(step);
        if (onStep) onStep(step);
    };
    try {
        return snapid::cell::executeRecoveryPlan(devices, plan, origin, settings, record, &cancel);
    } catch (const snapid::cell::SafetyStop& stop) {
        if (!cancel) throw; // a fault, not the user's Stop
        snapid::cell::PlanExecution stopped;
        stopped.end = snapid::cell::PlanExecution::End::Stopped;
        stopped.steps = reported;
        for (const auto& step : reported)
            if (step.motion && step.motion->kind == snapid::MotionKind::Shift) {
                stopped.correction.dx_mm += step.motion->dx_mm;
                stopped.correction.dtheta_z_deg += step.motion->dthetaZ_deg;
            }
        const std::size_t next = reported.size(); // one Motion step per plan step carried out
        auto interrupted = snapid::cell::recoveryStepNow(devices, origin, snapid::cell::RecoveryStepKind::Motion,
                                                         next < plan.steps.size() ? plan.steps[next].description : stop.what());
        if (next < plan.steps.size()) interrupted.motion = plan.steps[next];
        interrupted.moveEnd = snapid::cell::MoveEnd::Stopped;
        stopped.steps.push_back(interrupted);
        record(interrupted);
        return stopped;
    }
}

} // namespace snapid::studio::run
