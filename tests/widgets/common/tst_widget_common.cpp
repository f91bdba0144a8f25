// SPDX-License-Identifier: Apache-2.0
// widgets/common: the undo group follows the focus, a plan's steps and limits in words.
#include "common/FocusUndoGroup.h"
#include "common/MotionPlanText.h"
#include "common/SafetyLimitText.h"

#include "method/RecoveryPlanner.h"
#include "method/State.h"

#include <QLineEdit>
#include <QMenu>
#include <QTest>
#include <QUndoStack>
#include <QVBoxLayout>

using namespace snapid;
using namespace snapid::widgets;

class TestWidgetCommon : public QObject {
    Q_OBJECT
private slots:
    void theActiveStackFollowsTheFocus() {
        QWidget window;
        auto* layout = new QVBoxLayout(&window);
        auto* plain = new QLineEdit(&window);
        auto* view = new QWidget(&window);
        auto* inView = new QLineEdit(view);
        layout->addWidget(plain);
        layout->addWidget(view);
        (new QVBoxLayout(view))->addWidget(inView);
        QUndoStack windowStack, viewStack;
        FocusUndoGroup group;
        group.setDefaultStack(&windowStack);
        group.addScopedStack(&viewStack, view);
        QCOMPARE(group.activeStack(), &windowStack);
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        inView->setFocus();
        QTRY_COMPARE(group.activeStack(), &viewStack);
        plain->setFocus();
        QTRY_COMPARE(group.activeStack(), &windowStack);
        // A popup (the opened Edit menu) keeps the stack the focus had.
        inView->setFocus();
        QTRY_COMPARE(group.activeStack(), &viewStack);
        QMenu menu;
        group.followFocus(&menu);
        QCOMPARE(group.activeStack(), &viewStack);
    }

    void aPlansStepsAndTheLimitsThatBearOnThem() {
        RecoverySettings settings;
        // State 2 (dx > 0): back off, shift in -x, insert again.
        const MotionPlan plan = planRecovery(2, 4.85, settings);
        const QStringList steps = motionPlanText(plan);
        QCOMPARE(steps.size(), int(plan.steps.size()));
        // In English the words are core's log lines.
        for (size_t i = 0; i < plan.steps.size(); ++i)
            QCOMPARE(steps[int(i)], QString::fromStdString(plan.steps[i].description));
        QVERIFY2(steps.front().contains(QLatin1String("4.85")), qPrintable(steps.front()));
        const QStringList keys = motionPlanLimitKeys(plan);
        for (const char* key : {"workspaceX_mm", "workspaceAbove_mm", "workspaceBelow_mm", "maxSpeed_mm_s",
                                "maxInsertionSpeed_mm_s", "abortForce_N", "backOff_mm", "maxRecoveryStepX_mm",
                                "maxRetries"})
            QVERIFY2(keys.contains(QLatin1String(key)), key);
        // No rotation in the plan: no rotation limit; nothing in y.
        QVERIFY(!keys.contains(QLatin1String("workspaceRotation_deg")));
        QVERIFY(!keys.contains(QLatin1String("workspaceY_mm")));
        // The success plan only continues down.
        const QStringList success = motionPlanLimitKeys(planRecovery(kSuccessState, 5.0, settings));
        QVERIFY(success.contains(QLatin1String("abortForce_N")));
        QVERIFY(!success.contains(QLatin1String("maxRetries")) && !success.contains(QLatin1String("workspaceX_mm")));
    }

    void limitsHaveNamesNotKeys() {
        QCOMPARE(safetyLimitName(QStringLiteral("workspaceX_mm")), QStringLiteral("Workspace: x from the start pose"));
        // The abort's back-off is named as such: it is not the plan's back-off to the start height.
        QCOMPARE(safetyLimitName(QStringLiteral("backOff_mm")), QStringLiteral("Back-off after an abort"));
        for (const char* key : {"workspaceY_mm", "workspaceRotation_deg", "workspaceAbove_mm", "workspaceBelow_mm",
                                "maxSpeed_mm_s", "maxInsertionSpeed_mm_s", "maxAccel_mm_s2", "maxAngularSpeed_deg_s",
                                "maxAngularAccel_deg_s2", "abortForce_N", "abortTorque_Nm", "backOffSpeed_mm_s",
                                "maxRecoveryStepX_mm", "maxRecoveryStepTheta_deg", "maxRetries", "watchdogTimeout_ms"}) {
            const QString name = safetyLimitName(QLatin1String(key));
            QVERIFY2(name != QLatin1String(key) && !name.contains(QLatin1Char('_')), key);
        }
        QCOMPARE(safetyLimitName(QStringLiteral("noSuchLimit")), QStringLiteral("noSuchLimit"));
    }
};

QTEST_MAIN(TestWidgetCommon)
#include "tst_widget_common.moc"
