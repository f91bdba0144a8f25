// SPDX-License-Identifier: Apache-2.0
// The safe arm's own stops on the virtual cell: a refused move neither moves nor latches, the
// force and torque aborts back off and latch until acknowledge(), the back-off never leaves the
// workspace, and a user's stop between two moves is not lost.
#include "SafetyFixtures.h"

#include "cell/SafeRobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

using namespace snapid::cell;
using namespace snapid::cell::safety_test;
using namespace snapid::protocol;

class TestCellSafetyStops : public QObject {
    Q_OBJECT

private slots:
    void aRefusedMoveDoesNotMoveAndDoesNotLatch() {
        auto cell = std::make_unique<VirtualCell>();
        SafeRobotArm& arm = cell->safeArm();
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        const Eigen::Vector3d before = arm.tcpPose().position_mm;
        try {
            arm.moveToStartPose(offset(12.0, 0.0), linear(20.0, 200.0));
            QFAIL("the move 12 mm off the start pose was not refused");
        } catch (const SafetyStop&) {
            QFAIL("a refusal must not latch");
        } catch (const ArmError& e) {
            QVERIFY2(std::string(e.what()).find("workspaceX_mm") != std::string::npos, e.what());
        }
        QVERIFY(arm.tcpPose().position_mm.isApprox(before));
        QVERIFY(!arm.needsUser());
        QVERIFY_THROWS_EXCEPTION(ArmError, arm.moveRelative(down(3.0), linear(20.0))); // 20 mm/s into contact
        QVERIFY(arm.tcpPose().position_mm.isApprox(before));
        arm.moveRelative(down(-1.0), linear(20.0)); // still free to move
        QCOMPARE(arm.tcpPose().position_mm.z(), before.z() - 1.0);
    }

    void forceAbortBacksOffLatchesAndNeedsAcknowledge() {
        VirtualCellOptions options;
        options.safety = virtualCellSafetyLimits();
        options.safety.abortForce_N = 40.0;
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, options);
        SafeRobotArm& arm = cell->safeArm();
        double peak_N = 0.0;
        std::optional<double> tripZ; // the TCP when |F| first reached the abort limit
        cell->sensor().subscribe([&](const SensorSample& s) {
            peak_N = std::max(peak_N, std::hypot(s.wrench[0], s.wrench[1], s.wrench[2]));
            if (!tripZ && peak_N >= 40.0) tripZ = cell->arm().tcpPose().position_mm.z();
        });
        cell->resetPart(3);
        arm.moveToStartPose(offset(2.0, 0.0), linear(20.0, 200.0)); // jams on the rim
        arm.hold(0.2);
        cell->sensor().zero();
        const double startZ = arm.tcpPose().position_mm.z();
        StopCondition procedure;
        procedure.force_N = 150.0; // the campaign's own limit: the envelope's 40 N is the stricter
        try {
            arm.moveRelative(down(9.5), linear(3.0), procedure);
            QFAIL("no abort");
        } catch (const SafetyStop& e) {
            const std::string what = e.what();
            QVERIFY2(what.find("abortForce_N") != std::string::npos && what.find("backed off 2.0 mm") != std::string::npos, e.what());
        }
        QVERIFY(peak_N >= 40.0 && peak_N < 60.0); // stopped within a few samples of the limit
        QVERIFY(arm.needsUser());
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::ForceAbort);
        // Stopped on the ridges, far above the seat (6.7 mm below the start), then backed off 2 mm
        // up (the stop itself takes a few hundredths of a millimetre).
        QVERIFY(tripZ && *tripZ - startZ < 5.3);
        const double z = arm.tcpPose().position_mm.z();
        QVERIFY2(std::abs(z - (*tripZ - 2.0)) < 0.05, qPrintable(QString::number(z - *tripZ)));
        // Latched: nothing moves, holds neither, until the user acknowledges.
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.hold(0.1));
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0)));
        QCOMPARE(arm.tcpPose().position_mm.z(), z);
        arm.acknowledge();
        QVERIFY(!arm.needsUser());
        arm.moveRelative(down(-1.0), linear(5.0));
        QVERIFY(std::abs(arm.tcpPose().position_mm.z() - (z - 1.0)) < 1e-9);
    }

    void torqueAbortLatches() {
        VirtualCellOptions options;
        options.safety.abortTorque_Nm = 0.2; // a dtheta_z jam reaches ~0.35 N m by 150 N
        options.safety.abortForce_N = 200.0;
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, options);
        SafeRobotArm& arm = cell->safeArm();
        cell->resetPart(4);
        arm.moveToStartPose(offset(0.0, 2.0), linear(20.0, 200.0));
        arm.hold(0.2);
        cell->sensor().zero();
        StopCondition procedure;
        procedure.force_N = 150.0;
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(9.5), linear(3.0), procedure));
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::TorqueAbort);
        QVERIFY(arm.safetyStop()->reason.find("abortTorque_Nm") != std::string::npos);
        QVERIFY(!cell->partSeated());
    }

    void theBackOffNeverLeavesTheWorkspace() {
        VirtualCellOptions options;
        options.safety = virtualCellSafetyLimits();
        options.safety.abortForce_N = 40.0;
        options.safety.backOff_mm = 30.0; // from a few mm deep, 30 mm up is above workspaceAbove_mm (20 mm)
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, options);
        SafeRobotArm& arm = cell->safeArm();
        cell->resetPart(3);
        arm.moveToStartPose(offset(2.0, 0.0), linear(20.0, 200.0));
        arm.hold(0.2);
        cell->sensor().zero();
        StopCondition procedure;
        procedure.force_N = 150.0;
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(9.5), linear(3.0), procedure));
        const std::string reason = arm.safetyStop()->reason;
        QVERIFY2(reason.find("no back-off: safety envelope: workspaceAbove_mm") != std::string::npos, reason.c_str());
        QVERIFY(arm.tcpPose().position_mm.z() > start().position_mm.z()); // still below the start pose: not moved up
    }

    void aStopBetweenTwoMovesIsNotLost() {
        auto cell = std::make_unique<VirtualCell>();
        SafeRobotArm& arm = cell->safeArm();
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        const Eigen::Vector3d before = arm.tcpPose().position_mm;
        arm.stop(); // after the runner's cancel check, before its next move
        QCOMPARE(arm.moveRelative(down(-5.0), linear(5.0)).end, MoveEnd::Stopped);
        QVERIFY(arm.tcpPose().position_mm.isApprox(before)); // that move did not run
        QVERIFY(!arm.needsUser());                           // a user's stop: not latched
        QCOMPARE(arm.moveRelative(down(-1.0), linear(5.0)).end, MoveEnd::Completed); // consumed once
        arm.stop();
        arm.clearPendingStop(); // a new run on the user's command
        QCOMPARE(arm.moveRelative(down(-1.0), linear(5.0)).end, MoveEnd::Completed);
    }
};

QTEST_APPLESS_MAIN(TestCellSafetyStops)
#include "tst_cell_safety_stops.moc"
