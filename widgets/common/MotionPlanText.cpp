// SPDX-License-Identifier: Apache-2.0
#include "common/MotionPlanText.h"

#include <QCoreApplication>

namespace snapid::widgets {

namespace {

// The translation context of the plan's steps; lupdate reads it from the macro.
struct MotionPlanText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::MotionPlanText)
};

QString signedNumber(double v) { return (v >= 0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', 2); }

} // namespace

QString motionStepText(const MotionStep& s) {
    switch (s.kind) {
    case MotionKind::Continue:
        return MotionPlanText::tr("continue the insertion %1 mm in +z").arg(s.dz_mm, 0, 'f', 2);
    case MotionKind::Retreat:
        return MotionPlanText::tr("back off %1 mm in -z to the start height").arg(-s.dz_mm, 0, 'f', 2);
    case MotionKind::Shift: {
        QStringList parts;
        if (s.dx_mm != 0) parts << MotionPlanText::tr("%1 mm in x").arg(signedNumber(s.dx_mm));
        if (s.dthetaZ_deg != 0) parts << MotionPlanText::tr("%1° about z").arg(signedNumber(s.dthetaZ_deg));
        return MotionPlanText::tr("correct the offset: %1").arg(parts.join(QStringLiteral(", ")));
    }
    case MotionKind::Insert:
        return MotionPlanText::tr("insert again %1 mm in +z").arg(s.dz_mm, 0, 'f', 2);
    }
    return QString::fromStdString(s.description);
}

QStringList motionPlanText(const MotionPlan& plan) {
    QStringList lines;
    for (const MotionStep& s : plan.steps) lines << motionStepText(s);
    return lines;
}

QStringList motionPlanLimitKeys(const MotionPlan& plan) {
    bool x = false, y = false, rotation = false, up = false, down = false;
    for (const MotionStep& s : plan.steps) {
        x = x || s.dx_mm != 0;
        y = y || s.dy_mm != 0;
        rotation = rotation || s.dthetaZ_deg != 0;
        up = up || s.dz_mm < 0;
        down = down || s.dz_mm > 0;
    }
    const bool shift = x || y || rotation;
    // In the order of safetyLimitSpecs(); a free move is one at or above the start height.
    const std::pair<const char*, bool> keys[] = {
        {"workspaceX_mm", x},
        {"workspaceY_mm", y},
        {"workspaceRotation_deg", rotation},
        {"workspaceAbove_mm", up},
        {"workspaceBelow_mm", down},
        {"maxSpeed_mm_s", up || shift},
        {"maxInsertionSpeed_mm_s", down},
        {"maxAccel_mm_s2", !plan.steps.empty()},
        {"maxAngularSpeed_deg_s", rotation},
        {"abortForce_N", down},
        {"abortTorque_Nm", down},
        {"backOff_mm", down},
        {"maxRecoveryStepX_mm", x},
        {"maxRecoveryStepTheta_deg", rotation},
        {"maxRetries", shift},
    };
    QStringList result;
    for (const auto& [key, applies] : keys)
        if (applies) result << QString::fromLatin1(key);
    return result;
}

} // namespace snapid::widgets
