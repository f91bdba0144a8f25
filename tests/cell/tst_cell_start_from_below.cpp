// SPDX-License-Identifier: Apache-2.0
// The move to the start pose from inside the fixture: the safe arm retreats straight up to the
// start height first (a free move) and moves sideways there, so neither how far off a probing
// stopped (a streamed move finished a cycle late on a loaded host) nor where a stopped campaign or
// recovery run (`snapid run`, the Studio's Run) left the arm changes the path or makes the
// envelope refuse the approach speed. Before, both were
// refused: "maxInsertionSpeed_mm_s: linear speed of a move below the start height is 20.000 mm/s".
#include "cell/BatchSimulation.h"
#include "cell/Campaign.h"
#include "cell/PaperCampaigns.h"
#include "cell/RecoveryRunner.h"
#include "cell/SafeRobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/TrialProcedure.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "method/Trainer.h"

#include <QTemporaryDir>
#include <QTest>

#include <filesystem>
#include <memory>
#include <vector>

using namespace snapid::cell;
namespace fs = std::filesystem;

namespace {

// A success and three jams, each with probing.
CampaignPlan smallPlan() {
    CampaignSettings s;
    s.patterns = {PoseOffset{}, PoseOffset{.dx_mm = 2.0}, PoseOffset{.dtheta_z_deg = -2.0},
                  PoseOffset{.dx_mm = -1.5, .dtheta_z_deg = 1.5}};
    s.seed = 5;
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

/// The virtual arm, with every +x move (the probing's +x phase and its return from -x) overshooting
/// by `overshoot_mm`, as a streamed move finished late does: the probing ends 2 x overshoot_mm off
/// its centre, and the return to the start pose starts below the start height, off the vertical.
/// Records each move the safe arm passes on (all it does with an overshoot of 0).
class OvershootingArm final : public RobotArm {
public:
    OvershootingArm(RobotArm& arm, double overshoot_mm) : _arm(arm), _overshoot_mm(overshoot_mm) {}
    MoveReport moveToStartPose(const PoseOffset& o, const MotionSpeed& s) override {
        moves.push_back("start pose at " + std::to_string(s.speed_mm_s) + " mm/s");
        return _arm.moveToStartPose(o, s);
    }
    MoveReport moveRelative(const RelativeMove& d, const MotionSpeed& s, const StopCondition& c = {}) override {
        RelativeMove late = d;
        if (d.dx_mm > 0.0 && d.dz_mm == 0.0) late.dx_mm += _overshoot_mm;
        const bool straightUp = d.dx_mm == 0.0 && d.dy_mm == 0.0 && d.dz_mm < 0.0;
        moves.push_back(straightUp ? "up " + std::to_string(-d.dz_mm) + " mm at " + std::to_string(s.speed_mm_s) + " mm/s"
                                   : std::string("relative"));
        return _arm.moveRelative(late, s, c);
    }
    void hold(double seconds) override { _arm.hold(seconds); }
    void stop() override { _arm.stop(); }
    TaskPose tcpPose() const override { return _arm.tcpPose(); }
    std::array<double, 6> jointAngles() const override { return _arm.jointAngles(); }
    std::vector<std::string> moves;

private:
    RobotArm& _arm;
    double _overshoot_mm;
};

/// The part supply of a real cell after a stop inside the fixture: the operator puts a new part
/// in the gripper, but the arm stays where it stopped (here: 1 mm below the start height, 0.5 mm
/// off in x, through `arm` at 5 mm/s, a contact move the envelope allows).
class ArmLeftInTheFixture final : public CellFixture {
public:
    ArmLeftInTheFixture(VirtualCell& cell, RobotArm& arm) : _cell(cell), _arm(arm) {}
    void resetPart(std::uint64_t seed) override {
        _cell.resetPart(seed); // the arm at the reset pose, 10 mm above the start pose
        if (!leaveArmBelow) return;
        leaveArmBelow = false;
        RelativeMove into;
        into.dx_mm = 0.5;
        into.dz_mm = _cell.safeArm().envelope().nominalStart().position_mm.z() + 1.0 - _arm.tcpPose().position_mm.z();
        MotionSpeed slow;
        slow.speed_mm_s = 5.0;
        slow.accel_mm_s2 = 100.0;
        _arm.moveRelative(into, slow);
        below = _arm.tcpPose();
    }
    bool partSeated() const override { return _cell.partSeated(); }
    bool leaveArmBelow = false;
    TaskPose below;

private:
    VirtualCell& _cell;
    RobotArm& _arm;
};

void compareStatesAndOutcomes(const snapid::Dataset& a, const snapid::Dataset& b) {
    QCOMPARE(a.trials.size(), b.trials.size());
    for (std::size_t i = 0; i < a.trials.size(); ++i) {
        QCOMPARE(a.trials[i].id, b.trials[i].id);
        QCOMPARE(a.trials[i].state, b.trials[i].state);
        QCOMPARE(a.trials[i].outcome, b.trials[i].outcome);
    }
}

MotionSpeed approach() { return approachSpeed(TrialProcedureSettings{}); }

} // namespace

class TestCellStartFromBelow : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    fs::path root() const { return _dir.path().toStdString(); }

private slots:
    void initTestCase() {
        auto reference = std::make_unique<VirtualCell>();
        runCampaign(reference->devices(), root() / "reference", smallPlan());
    }

    // The case seen under load on the emulated cell: the probing's four streamed moves end 0.08 mm
    // off their centre, more than the 0.05 mm a straight retreat may stray.
    void aProbingThatEndsOffItsCentreStillReturnsToTheStartPose() {
        auto cell = std::make_unique<VirtualCell>();
        OvershootingArm late(cell->arm(), 0.04);
        SafeRobotArm arm(late, cell->sensor(), cell->safeArm().envelope());
        const SafetyEnvelope& envelope = arm.envelope();

        const CampaignResult r = runCampaign({arm, cell->sensor(), cell->fixture()}, root() / "late", smallPlan());
        QCOMPARE(r.written, 4);
        QVERIFY(!arm.needsUser());
        compareStatesAndOutcomes(snapid::loadDataset(root() / "late"), snapid::loadDataset(root() / "reference"));

        // Each trial's return after probing: straight up at the approach speed, then the start pose.
        int returns = 0;
        for (std::size_t i = 1; i < late.moves.size(); ++i)
            if (late.moves[i].rfind("start pose", 0) == 0 && late.moves[i - 1].rfind("up ", 0) == 0) {
                ++returns;
                QVERIFY2(late.moves[i - 1].find("at 20.0") != std::string::npos, late.moves[i - 1].c_str());
            }
        QCOMPARE(returns, 4);

        // Where the direct move would have been judged: off the vertical, below the start height.
        TaskPose off = envelope.startPoseTarget({});
        off.position_mm += Eigen::Vector3d(0.08, 0.0, 5.0);
        QVERIFY(envelope.movesSidewaysBelowTheStartHeight(off, envelope.startPoseTarget({})));
        const SafetyVerdict direct = envelope.check({off, envelope.startPoseTarget({}), approach()});
        QVERIFY(!direct.allowed);
        QVERIFY2(direct.reason.find("maxInsertionSpeed_mm_s: linear speed of a move below the start height is 20.000 mm/s") !=
                     std::string::npos,
                 direct.reason.c_str());
    }

    // A campaign stopped with the arm inside the fixture and resumed there (a real cell's operator
    // supplies the part and leaves the arm): the resume retreats straight up first and completes
    // with the uninterrupted run's trials.
    void aResumeFromBelowTheStartHeightRetreatsFirst() {
        const fs::path folder = root() / "resumed";
        const CampaignPlan plan = smallPlan();
        {
            auto first = std::make_unique<VirtualCell>();
            std::atomic<bool> cancel{false};
            CampaignControl control;
            control.cancel = &cancel;
            control.onProgress = [&](const CampaignProgress& p) { cancel = p.done >= 2; };
            runCampaign(first->devices(), folder, plan, control);
        }
        const std::size_t kept = snapid::loadDataset(folder).trials.size();
        QVERIFY(kept >= 2 && kept < 4);

        auto cell = std::make_unique<VirtualCell>();
        ArmLeftInTheFixture fixture(*cell, cell->safeArm());
        fixture.leaveArmBelow = true;
        const CampaignResult r = resumeCampaign({cell->safeArm(), cell->sensor(), fixture}, folder);
        QCOMPARE(r.resumed, static_cast<int>(kept));
        QCOMPARE(r.written, 4 - static_cast<int>(kept));
        QVERIFY(!fixture.leaveArmBelow); // the resume started below the start height
        const SafetyEnvelope& envelope = cell->safeArm().envelope();
        QVERIFY(envelope.belowStartHeight(fixture.below));
        QVERIFY(envelope.movesSidewaysBelowTheStartHeight(fixture.below, envelope.startPoseTarget(plan.trials[kept].offset)));
        compareStatesAndOutcomes(snapid::loadDataset(folder), snapid::loadDataset(root() / "reference"));
    }

    // A recovery run (runRecovery: `snapid run` and the Studio's Run) started with the arm left
    // inside the fixture, as after a run stopped there: its approach leaves the fixture straight
    // up first, then the run identifies, corrects and ends as the same run from the reset pose.
    void aRecoveryRunFromBelowTheStartHeightRetreatsFirst() {
        snapid::TrainingSettings quick;
        quick.search = false; // any model: the motions are under test
        const snapid::Model model = snapid::trainModel(simulatePlan(paperTrainingPlan(0, 3), "train"), quick);
        const PoseOffset offset{.dx_mm = 1.5};
        const std::uint64_t seed = 101;
        auto plain = std::make_unique<VirtualCell>();
        const RecoveryRun reference = runRecovery(plain->devices(), model, offset, seed);

        auto cell = std::make_unique<VirtualCell>();
        OvershootingArm recorder(cell->arm(), 0.0);
        SafeRobotArm arm(recorder, cell->sensor(), cell->safeArm().envelope());
        ArmLeftInTheFixture fixture(*cell, arm);
        fixture.leaveArmBelow = true;
        const RecoveryRun run = runRecovery({arm, cell->sensor(), fixture}, model, offset, seed);
        QVERIFY(!fixture.leaveArmBelow); // the run started below the start height
        const SafetyEnvelope& envelope = arm.envelope();
        QVERIFY(envelope.belowStartHeight(fixture.below));
        QVERIFY(envelope.movesSidewaysBelowTheStartHeight(fixture.below, envelope.startPoseTarget(offset)));
        QVERIFY(!arm.needsUser());

        // The fixture's move in, then straight up out of the fixture, then the start pose.
        QVERIFY2(recorder.moves.size() >= 3, std::to_string(recorder.moves.size()).c_str());
        QCOMPARE(recorder.moves[0], std::string("relative"));
        QVERIFY2(recorder.moves[1].rfind("up ", 0) == 0, recorder.moves[1].c_str());
        QVERIFY2(recorder.moves[2].rfind("start pose", 0) == 0, recorder.moves[2].c_str());

        qInfo("from below: %d insertion(s), %s; from the reset pose: %d, %s", run.attempts,
              run.seated ? "seated" : "not seated", reference.attempts, reference.seated ? "seated" : "not seated");
        QCOMPARE(run.attempts, reference.attempts);
        QCOMPARE(run.seated, reference.seated);
        QCOMPARE(run.decisions.size(), reference.decisions.size());
        for (std::size_t i = 0; i < run.decisions.size(); ++i)
            QCOMPARE(run.decisions[i].state, reference.decisions[i].state);
        QCOMPARE(run.finalOffset.dx_mm, reference.finalOffset.dx_mm);
        QCOMPARE(run.finalOffset.dtheta_z_deg, reference.finalOffset.dtheta_z_deg);
    }
};

QTEST_APPLESS_MAIN(TestCellStartFromBelow)
#include "tst_cell_start_from_below.moc"
