// SPDX-License-Identifier: Apache-2.0
// checkPlanSize: a plan is too small to train when the smallest node a tree can have (the two
// states with the fewest trials) keeps no more than p trials in some fold; the numbers behind
// the verdict are the tree builder's own (stratified folds, k clamped to the node's trials).
#include "method/PlanSizeCheck.h"

#include <QTest>

using namespace snapid;

class TestPlanSize : public QObject {
    Q_OBJECT
private slots:
    void paperGridTrains() {
        // The 81-offset grid: 9 trials of every state.
        const PlanSizeVerdict v = checkPlanSize({{{1, 9}, {2, 9}, {3, 9}, {4, 9}, {5, 9}, {6, 9}, {7, 9}, {8, 9}, {9, 9}}});
        QVERIFY(v.trainable);
        QVERIFY(v.reason.empty());
        QCOMPARE(v.stateCount, 9);
        QCOMPARE(v.nodeTrials, 18); // states 1 and 2
        QCOMPARE(v.fitTrials, 18 - 4);
    }

    void twentyFiveOffsetsDoNot() {
        // The 5 x 5 grid: one success, two of each single-axis error, four of each double.
        const PlanSizeVerdict v = checkPlanSize({{{1, 1}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 4}, {7, 4}, {8, 4}, {9, 4}}});
        QVERIFY(!v.trainable);
        QCOMPARE(v.smallStateA, 1);
        QCOMPARE(v.smallStateB, 2);
        QCOMPARE(v.nodeTrials, 3);
        QCOMPARE(v.fitTrials, 2); // 3 folds of one trial: the message of training itself
        QVERIFY2(v.reason.find("keeps 2 of its 3 trials") != std::string::npos, v.reason.c_str());
    }

    void thresholdFollowsFoldsAndComponents() {
        // Two states of 3 trials: 5 folds of 6 -> largest fold 2, 4 left.
        PlanSize size{{{2, 3}, {7, 3}}, 5, 3};
        QVERIFY(checkPlanSize(size).trainable);
        size.components = 4; // 4 left cannot fit 4 scores
        QVERIFY(!checkPlanSize(size).trainable);
        size.folds = 2; // halves: 3 left
        size.components = 2;
        QVERIFY(checkPlanSize(size).trainable);
        size.components = 3;
        QVERIFY(!checkPlanSize(size).trainable);
        size.folds = 50; // clamped to the node's 6 trials: leave-one-out, 5 left
        size.components = 4;
        QVERIFY(checkPlanSize(size).trainable);
    }

    void oneStateOrNoneIsNotAProblemToTrain() {
        QVERIFY(!checkPlanSize({{{1, 40}}}).trainable);
        QVERIFY(!checkPlanSize({}).trainable);
        QVERIFY(!checkPlanSize({{{1, 40}, {3, 0}}}).trainable); // a state with no trials is not reached
        QCOMPARE(checkPlanSize({{{1, 40}}}).stateCount, 1);
    }
};

QTEST_GUILESS_MAIN(TestPlanSize)
#include "tst_plan_size.moc"
