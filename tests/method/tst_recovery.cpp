// SPDX-License-Identifier: Apache-2.0
// Recovery planner: the paper's motions per state, the signs of the corrections, the bounds.
#include "method/RecoveryPlanner.h"
#include "method/State.h"

#include <QTest>

using namespace snapid;

class TestRecovery : public QObject {
    Q_OBJECT
private slots:
    void successContinuesTheInsertion() {
        RecoverySettings s;
        const MotionPlan plan = planRecovery(1, 5.4, s);
        QCOMPARE(plan.steps.size(), size_t(1));
        QVERIFY(plan.steps[0].kind == MotionKind::Continue);
        QCOMPARE(plan.steps[0].dz_mm, 6.0 - 5.4);
    }

    void errorsBackOffCorrectAndInsertAgain() {
        RecoverySettings s;
        for (int state = 2; state <= 9; ++state) {
            const MotionPlan plan = planRecovery(state, 5.4, s);
            QCOMPARE(plan.steps.size(), size_t(3));
            QVERIFY(plan.steps[0].kind == MotionKind::Retreat);
            QCOMPARE(plan.steps[0].dz_mm, -5.4);
            QVERIFY(plan.steps[1].kind == MotionKind::Shift);
            // Opposite to the identified offset: dx > 0 is corrected by -1 mm, and so on.
            QCOMPARE(plan.steps[1].dx_mm, -stateDxSign(state) * 1.0);
            QCOMPARE(plan.steps[1].dthetaZ_deg, -stateDthetaSign(state) * 1.0);
            QCOMPARE(plan.steps[1].dz_mm, 0.0);
            QVERIFY(plan.steps[2].kind == MotionKind::Insert);
            QCOMPARE(plan.steps[2].dz_mm, 6.0);
        }
        // State 7 (dx > 0, dtheta_z < 0): -x and +theta.
        const MotionPlan seven = planRecovery(7, 5.0, s);
        QCOMPARE(seven.steps[1].dx_mm, -1.0);
        QCOMPARE(seven.steps[1].dthetaZ_deg, +1.0);
        QVERIFY(QString::fromStdString(seven.steps[1].description).contains("-1.00 mm in x"));
    }

    void stepsAreBounded() {
        RecoverySettings s;
        s.stepX_mm = 2.5; // above the 2 mm bound
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planRecovery(2, 5.0, s));
        s = {};
        s.stepThetaZ_deg = 3.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planRecovery(4, 5.0, s));
        s = {};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planRecovery(2, 7.0, s)); // deeper than the insertion
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planRecovery(0, 1.0, s));
        s.insertionSpeed_mm_s = 0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, planRecovery(1, 1.0, s));
    }
};

QTEST_APPLESS_MAIN(TestRecovery)
#include "tst_recovery.moc"
