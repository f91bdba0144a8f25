// SPDX-License-Identifier: Apache-2.0
#include "common/SafetyLimitText.h"

#include <QCoreApplication>

#include <utility>

namespace snapid::widgets {

namespace {
// The translation context of the limit names; lupdate reads it from the macro.
struct SafetyLimitText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::SafetyLimitText)
};
} // namespace

QString safetyLimitName(const QString& key) {
    // The keys of core/cell SafetyLimits (safetyLimitSpecs()), in its order.
    static const std::pair<const char*, const char*> kNames[] = {
        {"workspaceX_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Workspace: x from the start pose")},
        {"workspaceY_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Workspace: y from the start pose")},
        {"workspaceRotation_deg", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Workspace: tool rotation")},
        {"workspaceAbove_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Workspace: height above the start pose")},
        {"workspaceBelow_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Workspace: depth below the start pose")},
        {"maxSpeed_mm_s", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Speed of free moves")},
        {"maxInsertionSpeed_mm_s", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Speed of contact moves")},
        {"maxAccel_mm_s2", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Linear acceleration")},
        {"maxAngularSpeed_deg_s", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Angular speed")},
        {"maxAngularAccel_deg_s2", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Angular acceleration")},
        {"abortForce_N", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Abort force |F|")},
        {"abortTorque_Nm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Abort torque |T|")},
        {"backOff_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Back-off after an abort")},
        {"backOffSpeed_mm_s", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Back-off speed after an abort")},
        {"maxRecoveryStepX_mm", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Largest recovery shift in x")},
        {"maxRecoveryStepTheta_deg", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Largest recovery turn about z")},
        {"maxRetries", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Corrections of one assembly")},
        {"watchdogTimeout_ms", QT_TRANSLATE_NOOP("snapid::widgets::SafetyLimitText", "Sensor watchdog")},
    };
    for (const auto& [k, name] : kNames)
        if (key == QLatin1String(k)) return SafetyLimitText::tr(name);
    return key;
}

} // namespace snapid::widgets
