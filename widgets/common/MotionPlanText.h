// SPDX-License-Identifier: Apache-2.0
// A recovery plan as the views show it: each step in words (translated; core's description is the
// English log line), and the safety limits that bear on its steps.
#pragma once

#include "method/RecoveryPlanner.h"

#include <QString>
#include <QStringList>

namespace snapid::widgets {

/// "back off 4.85 mm in -z to the start height", "correct the offset: +1.00 mm in x", ...
QString motionStepText(const MotionStep& step);
/// Every step's text, in order.
QStringList motionPlanText(const MotionPlan& plan);

/// The keys of the safety limits (core/cell SafetyLimits) the plan's steps must keep, in the
/// table's order: the workspace sides they move towards, the speed of their kind of move, the
/// recovery step bounds and the retries of a shift, and for moves in +z (contact) the force/torque
/// abort and the back-off that follows an abort.
QStringList motionPlanLimitKeys(const MotionPlan& plan);

} // namespace snapid::widgets
