// SPDX-License-Identifier: Apache-2.0
// Every fault the UR3 emulator injects, through Ur3Arm: the move ends with a clear ArmError, the
// emulated arm is stopped, and the arm reconnects or recovers where that makes sense.
#include "Ur3TestCell.h"

#include <QSignalSpy>
#include <QTest>

#include <thread>

using namespace snapid;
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

emulators::Ur3EmulatorSettings withFaults(const emulators::Ur3FaultInjection& faults) {
    emulators::Ur3EmulatorSettings s;
    s.faults = faults;
    return s;
}

cell::RelativeMove sideways(double dx_mm) {
    cell::RelativeMove m;
    m.dx_mm = dx_mm;
    return m;
}

cell::MotionSpeed speed(double mm_s) {
    cell::MotionSpeed s;
    s.speed_mm_s = mm_s;
    return s;
}

} // namespace

class TestUr3Faults : public QObject {
    Q_OBJECT
private slots:
    void droppedConnectionStopsTheArmAndReconnects() {
        emulators::Ur3FaultInjection f;
        f.dropConnectionAfter_s = 1.5;
        Ur3TestCell cell(withFaults(f));
        QSignalSpy errors(cell.arm.get(), &ur3::Ur3Arm::errorOccurred);
        cell.arm->connectToRobot();
        // 8 mm at 2 mm/s: the drop comes mid-move.
        const QString error = errorOf([&] { cell.arm->moveRelative(sideways(8.0), speed(2.0)); });
        QVERIFY2(error.contains("closed the connection"), qPrintable(error));
        QTRY_VERIFY(errors.count() >= 1); // emitted on the I/O thread, maybe just after the throw
        QVERIFY(!cell.arm->isConnected());
        // Nobody beats the heartbeat any more: the program's watchdog stops the arm.
        QTRY_VERIFY_WITH_TIMEOUT(!cell.worldMoving(), 2000);
        QTRY_VERIFY(!cell.emu().controller().interpreter().isRunning());
        QCOMPARE(cell.emu().controller().registers().outputInt(24), static_cast<int>(protocol::UrStreamingStatus::WatchdogStopped));
        // Later moves say why they cannot run; a reconnect brings the arm back.
        QVERIFY(errorOf([&] { cell.arm->moveRelative(sideways(1.0), {}); }).contains("reconnect"));
        cell.arm->connectToRobot();
        QCOMPARE(cell.arm->moveRelative(sideways(-1.0), {}).end, MoveEnd::Completed);
    }

    void addedLatencyStillMovesAccurately() {
        emulators::Ur3FaultInjection f;
        f.latency_ms = 20.0;
        Ur3TestCell cell(withFaults(f));
        cell.arm->connectToRobot();
        const cell::TaskPose start = cell.arm->tcpPose();
        QCOMPARE(cell.arm->moveRelative(sideways(3.0), {}).end, MoveEnd::Completed);
        // The stop comes ~2 x 20 ms late at 10 mm/s.
        const double dx = cell.worldPose().position_mm.x() - start.position_mm.x();
        QVERIFY2(std::abs(dx - 3.0) < 0.6, qPrintable(QString::number(dx)));
        QVERIFY(!cell.worldMoving());
    }

    void protectiveStopDuringInsertionNeedsAnExplicitUnlock() {
        emulators::Ur3FaultInjection f;
        f.protectiveStopAfterStreaming_s = 0.3;
        Ur3TestCell cell(withFaults(f));
        cell.arm->connectToRobot();
        const QString error = errorOf([&] { cell.arm->moveRelative(sideways(5.0), speed(5.0)); });
        QVERIFY2(error.contains("protective stop"), qPrintable(error));
        QTRY_VERIFY(!cell.worldMoving());
        QVERIFY(cell.arm->isConnected()); // the connection is fine; the robot is not
        // Nothing unlocks it by itself: the next move is refused ...
        const QString refused = errorOf([&] { cell.arm->moveRelative(sideways(-1.0), {}); });
        QVERIFY2(refused.contains("protective stop"), qPrintable(refused));
        QCOMPARE(cell.emu().controller().snapshot().safetyMode, protocol::UrSafetyMode::ProtectiveStop);
        // ... until the user unlocks it.
        cell.arm->unlockProtectiveStop();
        QCOMPARE(cell.arm->moveRelative(sideways(-1.0), {}).end, MoveEnd::Completed);
    }

    void protectiveStopOnHighForce() {
        emulators::Ur3FaultInjection f;
        f.protectiveStopAboveFz_N = 20.0;
        Ur3TestCell cell(withFaults(f));
        cell.arm->connectToRobot();
        cell.arm->moveToStartPose({}, {});
        cell::RelativeMove down;
        down.dz_mm = 16.0;
        const QString error = errorOf([&] { cell.arm->moveRelative(down, {}); });
        QVERIFY2(error.contains("protective stop"), qPrintable(error));
        QTRY_VERIFY(!cell.worldMoving());
        QVERIFY(cell.worldPose().position_mm.z() > 0.0); // it stopped in contact, not at the target
    }

    void stalledStreamStopsTheArm() {
        emulators::Ur3FaultInjection f;
        f.stallRtdeAfter_s = 1.0;
        Ur3TestCell cell(withFaults(f));
        cell.arm->connectToRobot();
        const QString error = errorOf([&] { cell.arm->moveRelative(sideways(8.0), speed(2.0)); });
        QVERIFY2(error.contains("stalled"), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(!cell.worldMoving(), 2000);
        QTRY_VERIFY(!cell.emu().controller().interpreter().isRunning());
        QVERIFY(!cell.arm->isConnected());
        cell.arm->connectToRobot(); // a fresh session streams again (the stall fires once)
        QCOMPARE(cell.arm->moveRelative(sideways(-1.0), {}).end, MoveEnd::Completed);
    }
};

QTEST_GUILESS_MAIN(TestUr3Faults)
#include "tst_ur3_faults.moc"
