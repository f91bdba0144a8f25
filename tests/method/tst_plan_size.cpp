// SPDX-License-Identifier: Apache-2.0
// checkPlanSize: a plan is too small for the settings when the smallest node a tree can have (the
// two states with the fewest trials) keeps no more than p trials in some fold; training then
// still runs and that node uses fewer scores, leave-one-out or becomes a leaf. The numbers are
// the tree builder's own (stratified folds, k clamped to the node's trials, TreeBuilder::planNode).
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
        QVERIFY(v.fullSettings);
        QVERIFY(v.reason.empty());
        QCOMPARE(v.nodeComponents, 2);
        QCOMPARE(v.stateCount, 9);
        QCOMPARE(v.nodeTrials, 18); // states 1 and 2
        QCOMPARE(v.fitTrials, 18 - 4);
    }

    void twentyFiveOffsetsTrainWithFewerScores() {
        // The 5 x 5 grid: one success, two of each single-axis error, four of each double.
        const PlanSizeVerdict v = checkPlanSize({{{1, 1}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 4}, {7, 4}, {8, 4}, {9, 4}}});
        QVERIFY(v.trainable);
        QVERIFY(!v.fullSettings);
        QCOMPARE(v.smallStateA, 1);
        QCOMPARE(v.smallStateB, 2);
        QCOMPARE(v.nodeTrials, 3);
        QCOMPARE(v.fitTrials, 2); // 3 folds of one trial
        QVERIFY(!v.nodeLeaf);
        QVERIFY(!v.nodeLeaveOneOut);
        QCOMPARE(v.nodeComponents, 1); // the training's warning: "1 fPCA score instead of 2"
        QVERIFY2(v.reason.find("keeps 2 of its 3 trials") != std::string::npos, v.reason.c_str());
        QVERIFY2(v.reason.find("the node uses 1 score instead") != std::string::npos, v.reason.c_str());
        QVERIFY2(v.reason.find("stops") == std::string::npos, v.reason.c_str());
    }

    void twoTrialsMakeALeaf() {
        // States 4 and 8 with one trial each: a node of 2 trials cannot be cross-validated; the
        // tree builder keeps the state with more trials, on a tie the lower number.
        const PlanSizeVerdict v = checkPlanSize({{{1, 9}, {4, 1}, {8, 1}}});
        QVERIFY(v.trainable);
        QVERIFY(!v.fullSettings);
        QVERIFY(v.nodeLeaf);
        QCOMPARE(v.leafState, 4);
        QVERIFY2(v.reason.find("becomes a leaf of state 4 and the tree cannot identify state 8") != std::string::npos,
                 v.reason.c_str());
    }

    void oneFoldTooManyFallsBackToLeaveOneOut() {
        // 2 + 1 trials with p = 1 and 2 folds: the largest fold holds 2, leaving 1 curve; leave-one-out
        // leaves 2, enough for one score.
        const PlanSizeVerdict v = checkPlanSize({{{2, 2}, {3, 1}}, 2, 1});
        QVERIFY(!v.fullSettings);
        QVERIFY(v.nodeLeaveOneOut);
        QCOMPARE(v.nodeComponents, 1);
        QVERIFY2(v.reason.find("1 score and leave-one-out instead") != std::string::npos, v.reason.c_str());
    }

    void thresholdFollowsFoldsAndComponents() {
        // Two states of 3 trials: 5 folds of 6 -> largest fold 2, 4 left.
        PlanSize size{{{2, 3}, {7, 3}}, 5, 3};
        QVERIFY(checkPlanSize(size).fullSettings);
        size.components = 4; // 4 left cannot fit 4 scores: 3 instead
        QVERIFY(!checkPlanSize(size).fullSettings);
        QCOMPARE(checkPlanSize(size).nodeComponents, 3);
        size.folds = 2; // halves: 3 left
        size.components = 2;
        QVERIFY(checkPlanSize(size).fullSettings);
        size.components = 3;
        QVERIFY(!checkPlanSize(size).fullSettings);
        size.folds = 50; // clamped to the node's 6 trials: leave-one-out, 5 left
        size.components = 4;
        QVERIFY(checkPlanSize(size).fullSettings);
    }

    void oneStateOrNoneIsNotAProblemToTrain() {
        QVERIFY(!checkPlanSize({{{1, 40}}}).trainable);
        QVERIFY(!checkPlanSize({{{1, 40}}}).fullSettings);
        QVERIFY(!checkPlanSize({}).trainable);
        QVERIFY(!checkPlanSize({{{1, 40}, {3, 0}}}).trainable); // a state with no trials is not reached
        QCOMPARE(checkPlanSize({{{1, 40}}}).stateCount, 1);
    }
};

QTEST_GUILESS_MAIN(TestPlanSize)
#include "tst_plan_size.moc"
