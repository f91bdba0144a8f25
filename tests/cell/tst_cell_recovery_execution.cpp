// SPDX-License-Identifier: Apache-2.0
// Identification and recovery as two calls (RecoveryExecution.h) on the virtual cell: the plan of
// the decision executed later seats the part; a stop during a plan step halts the arm and ends the
// execution as stopped with nothing moved after it; a cancelled execution does not move at all.
#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "cell/RecoveryExecution.h"
#include "cell/RecoveryRunner.h"
#include "cell/VirtualCell.h"
#include "method/State.h"
#include "method/Trainer.h"

#include <QTest>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

using namespace snapid::cell;

namespace {

PoseOffset offset(double dx, double dth) {
    PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

// A part that seats at (0.5 mm, -0.5 deg), where the correction of state 7 leads (the part's
// variation makes some seeds' parts jam there).
constexpr std::uint64_t kSeed = 12;

} // namespace

class TestCellRecoveryExecution : public QObject {
    Q_OBJECT
    snapid::Model _model;
    RecoveryRunSettings _settings;

private slots:
    void initTestCase() {
        // The paper's 9 x 9 grid once: every state's neighbourhood.
        _model = snapid::trainModel(simulatePlan(paperTrainingPlan(0, 3), "train"), snapid::TrainingSettings{});
    }

    void theDecisionsPlanExecutedLaterSeatsThePart() {
        VirtualCell cell;
        // Each recorded phase is announced as it begins (the live plot's markers), in order.
        std::vector<snapid::Phase> heard;
        CellDevices devices = cell.devices();
        devices.phaseStarted = [&](snapid::Phase phase, double) { heard.push_back(phase); };
        const IdentifiedInsertion insertion = identifyInsertion(devices, _model, offset(1.5, -1.5), kSeed, _settings);
        QCOMPARE(insertion.decision.state, 7);
        QCOMPARE(int(heard.size()), int(insertion.phases.size()));
        QCOMPARE(heard.front(), snapid::Phase::Assembly);
        if (insertion.decision.probed) QCOMPARE(heard.back(), snapid::Phase::ProbeNx);
        QVERIFY(insertion.phases.count(snapid::Phase::Assembly));
        QCOMPARE(insertion.phases.count(snapid::Phase::ProbePx) != 0, insertion.decision.probed);
        QCOMPARE(insertion.steps.back().kind, RecoveryStepKind::Decide);
        QVERIFY(!cell.partSeated());

        const snapid::MotionPlan plan = snapid::planRecovery(
            insertion.decision.state, plannedInsertedDepth_mm(insertion, _settings.recovery), _settings.recovery);
        const PlanExecution done = executeRecoveryPlan(cell.devices(), plan, insertion.origin, _settings);
        QCOMPARE(done.end, PlanExecution::End::Completed);
        QVERIFY(done.seated);
        QVERIFY(cell.partSeated());
        QCOMPARE(done.steps.size(), plan.steps.size() + 1);
        QCOMPARE(done.steps.back().kind, RecoveryStepKind::Outcome);
        QCOMPARE(done.correction.dx_mm, -1.0);
        QCOMPARE(done.correction.dtheta_z_deg, 1.0);
        for (std::size_t i = 0; i < plan.steps.size(); ++i) QCOMPARE(*done.steps[i].moveEnd, MoveEnd::Completed);
    }

    // runRecovery's retry: the plan cut before its "insert again" (no outcome is read with the
    // part out), then the next attempt identified from the corrected pose.
    void aRetryIsIdentifiedAgainFromTheCorrectedPose() {
        VirtualCell cell;
        const IdentifiedInsertion first = identifyInsertion(cell.devices(), _model, offset(1.5, -1.5), kSeed, _settings);
        QCOMPARE(first.decision.state, 7);
        snapid::MotionPlan plan = snapid::planRecovery(7, plannedInsertedDepth_mm(first, _settings.recovery),
                                                       _settings.recovery);
        plan.steps.pop_back(); // the insert again
        const PlanExecution corrected = executeRecoveryPlan(cell.devices(), plan, first.origin, _settings);
        QCOMPARE(corrected.end, PlanExecution::End::Completed);
        QCOMPARE(corrected.steps.size(), plan.steps.size()); // motions only, no outcome
        QVERIFY(!corrected.seated);
        QCOMPARE(corrected.steps.back().attempt, 1);

        const IdentifiedInsertion again =
            identifyInsertionAgain(cell.devices(), _model, first, corrected.correction, _settings);
        QCOMPARE(again.origin.attempt, 2);
        QCOMPARE(again.origin.t0_s, first.origin.t0_s);
        QCOMPARE(again.offset.dx_mm, 0.5);
        QCOMPARE(again.offset.dtheta_z_deg, -0.5);
        QCOMPARE(again.steps.front().kind, RecoveryStepKind::Assembly); // no reset, no approach
        for (const RecoveryStep& step : again.steps) QCOMPARE(step.attempt, 2);
        QVERIFY(again.steps.front().time_s > corrected.steps.back().time_s);
        QCOMPARE(again.decision.state, 1);
        const PlanExecution done = executeRecoveryPlan(
            cell.devices(),
            snapid::planRecovery(1, plannedInsertedDepth_mm(again, _settings.recovery), _settings.recovery),
            again.origin, _settings);
        QVERIFY(done.seated);
        QCOMPARE(done.steps.back().kind, RecoveryStepKind::Outcome);
        QCOMPARE(done.steps.back().attempt, 2);
    }

    void aReplicaReachesTheSameDepthAndTheSamePlanSeatsIt() {
        VirtualCell cell;
        const snapid::MotionPlan plan = snapid::planRecovery(7, 2.0, _settings.recovery);
        const RecoveryOrigin origin = reachInsertionDepth(cell.devices(), offset(1.5, -1.5), kSeed, 2.0, _settings);
        QVERIFY(cell.safeArm().tcpPose().position_mm.z() - origin.startZ_mm <= 2.0 + 1e-6);
        const PlanExecution done = executeRecoveryPlan(cell.devices(), plan, origin, _settings);
        QVERIFY(done.seated);
    }

    void stopDuringAStepHaltsTheArmAndNothingMovesAfter() {
        VirtualCellOptions paced;
        paced.pacing = Pacing::RealTime;
        VirtualCell cell(PartDescription::fourHookBox(), {}, paced);
        cell.setPacing(Pacing::Fast);
        const RecoveryOrigin origin = reachInsertionDepth(cell.devices(), offset(1.5, -1.5), kSeed, 2.0, _settings);
        const snapid::MotionPlan plan = snapid::planRecovery(7, 2.0, _settings.recovery);
        cell.setPacing(Pacing::RealTime);
        const auto z0 = cell.safeArm().tcpPose().position_mm.z();

        std::atomic<bool> cancel{false};
        PlanExecution done;
        std::thread worker([&] { done = executeRecoveryPlan(cell.devices(), plan, origin, _settings, {}, &cancel); });
        // The retreat is 2 mm at 10 mm/s (0.2 s): stop once it is under way.
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(cell.safeArm().tcpPose().position_mm.z() - z0) > 0.3, 5000);
        cancel = true;
        cell.safeArm().stop();
        worker.join();
        QCOMPARE(done.end, PlanExecution::End::Stopped);
        QCOMPARE(done.steps.size(), std::size_t(1));
        QCOMPARE(*done.steps.front().moveEnd, MoveEnd::Stopped);
        QVERIFY(!cell.partSeated());
        const auto rest = cell.safeArm().tcpPose().position_mm;
        QTest::qWait(100);
        QVERIFY((cell.safeArm().tcpPose().position_mm - rest).norm() < 1e-9);
    }

    void aCancelledExecutionDoesNotMove() {
        VirtualCell cell;
        const RecoveryOrigin origin = reachInsertionDepth(cell.devices(), offset(1.5, -1.5), kSeed, 2.0, _settings);
        const auto before = cell.safeArm().tcpPose().position_mm;
        std::atomic<bool> cancel{true};
        const PlanExecution done = executeRecoveryPlan(cell.devices(), snapid::planRecovery(7, 2.0, _settings.recovery),
                                                       origin, _settings, {}, &cancel);
        QCOMPARE(done.end, PlanExecution::End::Stopped);
        QVERIFY((cell.safeArm().tcpPose().position_mm - before).norm() < 1e-9);
    }

    void aStepOutsideTheBoundsIsRefusedBeforeItMoves() {
        VirtualCell cell;
        const RecoveryOrigin origin = reachInsertionDepth(cell.devices(), offset(1.5, -1.5), kSeed, 0.0, _settings);
        snapid::MotionPlan plan;
        plan.state = 7;
        plan.steps.push_back({snapid::MotionKind::Shift, -3.0, 0, 0, 0, 10.0, "too far"});
        const auto before = cell.safeArm().tcpPose().position_mm;
        QVERIFY_THROWS_EXCEPTION(std::exception, executeRecoveryPlan(cell.devices(), plan, origin, _settings));
        QVERIFY((cell.safeArm().tcpPose().position_mm - before).norm() < 1e-9);
    }

    void jsonOfAStepAndADecision() {
        RecoveryStep step;
        step.kind = RecoveryStepKind::Motion;
        step.moveEnd = MoveEnd::Stopped;
        step.motion = snapid::MotionStep{snapid::MotionKind::Retreat, 0, 0, -2.0, 0, 10.0, "back off"};
        const auto j = recoveryStepJson(step);
        QCOMPARE(j.at("move_end").get<std::string>(), std::string("stopped"));
        QCOMPARE(j.at("motion").at("kind").get<std::string>(), std::string("retreat"));
        snapid::Decision d;
        d.state = 7;
        QCOMPARE(decisionJson(d).at("state").get<int>(), 7);
    }
};

QTEST_GUILESS_MAIN(TestCellRecoveryExecution)
#include "tst_cell_recovery_execution.moc"
