// SPDX-License-Identifier: Apache-2.0
// Ur3Arm (the real driver) end to end against the emulated UR3: connection and identity, the
// readiness checks, movel to the start pose, streamed moves with a force StopCondition read from a
// ForceSensor over the emulated world, stop() from another thread, and SafeRobotArm over Ur3Arm.
#include "Ur3TestCell.h"

#include "cell/SafeRobotArm.h"
#include "emulators/ur3/SecondaryServer.h"

#include <QSignalSpy>
#include <QTest>

#include <thread>

using namespace snapid;
using cell::ArmError;
using cell::MoveEnd;

namespace {

template <typename F>
QString errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

double distance_mm(const cell::TaskPose& a, const cell::TaskPose& b) { return (a.position_mm - b.position_mm).norm(); }

} // namespace

class TestUr3Arm : public QObject {
    Q_OBJECT
private slots:
    void connectsAndReportsTheRobot() {
        Ur3TestCell cell;
        QSignalSpy connection(cell.arm.get(), &ur3::Ur3Arm::connectionChanged);
        cell.arm->connectToRobot();
        QVERIFY(cell.arm->isConnected());
        QCOMPARE(connection.count(), 1);
        const ur3::Ur3Status s = cell.arm->status();
        QCOMPARE(s.robotModel, QString("UR3"));
        QCOMPARE(s.softwareVersion, QString("3.15.7.106331"));
        QCOMPARE(s.controllerVersion, QString("3.15.7.106331"));
        QCOMPARE(s.rtdeProtocolVersion, 2);
        QCOMPARE(s.rtdeFrequency_Hz, 125.0);
        QCOMPARE(s.robotMode, protocol::UrRobotMode::Running);
        // The arm's pose is the world's, through the geometry and the tool offset.
        QVERIFY(distance_mm(cell.arm->tcpPose(), cell.worldPose()) < 1e-6);
    }

    void refusesToMoveUntilPoweredOnThenMoves() {
        Ur3TestCell cell({}, /*poweredOn=*/false);
        cell.arm->connectToRobot();
        const QString refusal = errorOf([&] { cell.arm->moveToStartPose({}, {}); });
        QVERIFY2(refusal.contains("POWER_OFF"), qPrintable(refusal));
        cell.arm->powerOnAndReleaseBrakes();
        QCOMPARE(cell.arm->status().robotMode, protocol::UrRobotMode::Running);
        cell::MotionSpeed fast;
        fast.speed_mm_s = 20.0;
        cell::PoseOffset offset;
        offset.dx_mm = 1.0;
        offset.dtheta_z_deg = 2.0;
        const cell::MoveReport r = cell.arm->moveToStartPose(offset, fast);
        QCOMPARE(r.end, MoveEnd::Completed);
        QVERIFY(r.duration_s > 0.3);
        const cell::TaskPose expected = cell.emu().world().inspect([&](const cell::VirtualCellWorld& w) { return w.startPose(offset); });
        QVERIFY2(distance_mm(cell.worldPose(), expected) < 1e-3, qPrintable(QString::number(distance_mm(cell.worldPose(), expected))));
        QVERIFY((cell.worldPose().rotation - expected.rotation).norm() < 1e-6);
        QVERIFY(!cell.worldMoving());
    }

    void streamedMovesReachTheirTarget() {
        Ur3TestCell cell;
        cell.arm->connectToRobot();
        const cell::TaskPose start = cell.arm->tcpPose();
        cell::RelativeMove delta;
        delta.dx_mm = 3.0;
        delta.dy_mm = -2.0;
        const cell::MoveReport r = cell.arm->moveRelative(delta, {});
        QCOMPARE(r.end, MoveEnd::Completed);
        QVERIFY(!cell.worldMoving());
        cell::TaskPose expected = start;
        expected.position_mm += Eigen::Vector3d(3.0, -2.0, 0.0);
        // The host ends the stream at its stopping distance: within a tenth of a millimetre.
        QVERIFY2(distance_mm(cell.worldPose(), expected) < 0.1, qPrintable(QString::number(distance_mm(cell.worldPose(), expected))));
        QVERIFY(std::abs(r.duration_s - 3.6 / 10.0) < 0.2);
    }

    void insertionStopsOnTheForceCondition() {
        Ur3TestCell cell;
        cell.arm->connectToRobot();
        cell.arm->moveToStartPose({}, {});
        cell.sensor->zero();
        cell::RelativeMove down;
        down.dz_mm = 16.0; // past the seat: the part must press on the fixture
        cell::StopCondition stop;
        stop.force_N = 40.0;
        const cell::MoveReport r = cell.arm->moveRelative(down, {}, stop);
        QCOMPARE(r.end, MoveEnd::ForceLimit);
        QVERIFY(!cell.worldMoving());
        const double z = cell.worldPose().position_mm.z();
        QVERIFY2(z > 0.0 && z < 16.0 - 3.3, qPrintable(QString::number(z))); // in the fixture, short of the target
        const auto f = cell.sensor->lastSample().wrench;
        QVERIFY(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) > 30.0); // still pressing after the stop
        // Back out: a plain completed move.
        cell::RelativeMove up;
        up.dz_mm = -5.0;
        QCOMPARE(cell.arm->moveRelative(up, {}).end, MoveEnd::Completed);
        QVERIFY(std::abs(cell.worldPose().position_mm.z() - (z - 5.0)) < 0.2);
    }

    void stopFromAnotherThreadEndsTheMove() {
        Ur3TestCell cell;
        cell.arm->connectToRobot();
        cell::MotionSpeed slow;
        slow.speed_mm_s = 2.0;
        cell::RelativeMove delta;
        delta.dx_mm = 8.0; // 4 s at 2 mm/s
        cell::MoveReport report;
        QString error;
        std::thread worker([&] {
            try {
                report = cell.arm->moveRelative(delta, slow);
            } catch (const std::exception& e) {
                error = e.what();
            }
        });
        QTRY_VERIFY(cell.worldMoving());
        cell.arm->stop();
        worker.join();
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QCOMPARE(report.end, MoveEnd::Stopped);
        QVERIFY(report.duration_s < 3.0);
        QVERIFY(!cell.worldMoving());
    }

    void safeArmRefusesAMoveOutOfTheWorkspace() {
        Ur3TestCell cell;
        cell.arm->connectToRobot();
        cell.arm->moveToStartPose({}, {});
        cell::SafeRobotArm safe(*cell.arm, *cell.sensor, cell::SafetyEnvelope(cell::SafetyLimits{}, cell.geometry.nominalStart()));
        const int programsBefore = cell.emu().secondaryServer().programsReceived();
        const cell::TaskPose before = cell.worldPose();
        cell::RelativeMove far;
        far.dx_mm = 50.0;
        const QString refusal = errorOf([&] { safe.moveRelative(far, {}); });
        QVERIFY2(refusal.contains("workspaceX_mm"), qPrintable(refusal));
        QVERIFY(!safe.needsUser()); // a refusal moves nothing and latches nothing
        QCOMPARE(cell.emu().secondaryServer().programsReceived(), programsBefore);
        QVERIFY(distance_mm(cell.worldPose(), before) < 1e-9);
        // Inside the box the same arm moves.
        cell::RelativeMove near;
        near.dx_mm = 1.0;
        QCOMPARE(safe.moveRelative(near, {}).end, MoveEnd::Completed);
    }
};

QTEST_GUILESS_MAIN(TestUr3Arm)
#include "tst_ur3_arm.moc"
