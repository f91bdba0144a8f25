// SPDX-License-Identifier: Apache-2.0
// The safety envelope's limits: every limit refuses a move with a message naming it (and allows
// the paper's moves at the bounds), bad limits are rejected naming the field, the defaults and
// their one description, and recovery steps and retries above their bounds are refused.
#include "SafetyFixtures.h"

#include "cell/OffsetPlan.h"
#include "cell/RecoveryRunner.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"

#include <QTest>

#include <Eigen/Geometry>

#include <memory>
#include <numbers>
#include <stdexcept>

using namespace snapid::cell;
using namespace snapid::cell::safety_test;

class TestCellSafetyLimits : public QObject {
    Q_OBJECT

private slots:
    void eachLimitRefusesNamingIt_data() {
        QTest::addColumn<double>("fromZ");  // from the start pose, mm (+ below)
        QTest::addColumn<double>("toX");
        QTest::addColumn<double>("toY");
        QTest::addColumn<double>("toZ");
        QTest::addColumn<double>("toRotZ_deg");
        QTest::addColumn<double>("speed");
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("angularSpeed");
        QTest::addColumn<double>("angularAccel");
        QTest::addColumn<QString>("limit"); // empty: allowed
        QTest::addColumn<QString>("values");
        //                                    fromZ  x     y     z     rz    v     a      w     wa
        QTest::newRow("x") << 0.0 << 10.5 << 0.0 << 0.0 << 0.0 << 20.0 << 200.0 << 20.0 << 100.0 << "workspaceX_mm" << "10.500 mm, the limit is 10.000 mm";
        QTest::newRow("y") << 0.0 << 0.0 << -11.0 << 0.0 << 0.0 << 20.0 << 200.0 << 20.0 << 100.0 << "workspaceY_mm" << "11.000 mm, the limit is 10.000 mm";
        QTest::newRow("above") << 0.0 << 0.0 << 0.0 << -25.0 << 0.0 << 20.0 << 200.0 << 20.0 << 100.0 << "workspaceAbove_mm" << "25.000 mm, the limit is 20.000 mm";
        QTest::newRow("below") << 0.0 << 0.0 << 0.0 << 12.0 << 0.0 << 3.0 << 30.0 << 20.0 << 100.0 << "workspaceBelow_mm" << "12.000 mm, the limit is 10.000 mm";
        QTest::newRow("rotation") << 0.0 << 0.0 << 0.0 << 0.0 << 12.0 << 20.0 << 200.0 << 20.0 << 100.0 << "workspaceRotation_deg" << "12.000 deg, the limit is 10.000 deg";
        QTest::newRow("free speed") << -10.0 << 0.0 << 0.0 << 0.0 << 0.0 << 60.0 << 200.0 << 20.0 << 100.0 << "maxSpeed_mm_s" << "60.000 mm/s, the limit is 50.000 mm/s";
        QTest::newRow("insertion speed") << 0.0 << 0.0 << 0.0 << 6.0 << 0.0 << 11.0 << 30.0 << 20.0 << 100.0 << "maxInsertionSpeed_mm_s" << "11.000 mm/s, the limit is 10.000 mm/s";
        QTest::newRow("sideways out of the fixture is contact") << 6.0 << 1.0 << 0.0 << 0.0 << 0.0 << 20.0 << 200.0 << 20.0 << 100.0 << "maxInsertionSpeed_mm_s" << "20.000 mm/s";
        QTest::newRow("turning out of the fixture is contact") << 6.0 << 0.0 << 0.0 << 0.0 << 1.0 << 20.0 << 200.0 << 20.0 << 100.0 << "maxInsertionSpeed_mm_s" << "20.000 mm/s";
        QTest::newRow("straight up out of the fixture is free") << 6.0 << 0.0 << 0.0 << 0.0 << 0.0 << 20.0 << 200.0 << 20.0 << 100.0 << "" << "";
        QTest::newRow("accel") << 0.0 << 0.0 << 0.0 << -5.0 << 0.0 << 20.0 << 600.0 << 20.0 << 100.0 << "maxAccel_mm_s2" << "600.000 mm/s^2, the limit is 500.000 mm/s^2";
        QTest::newRow("angular speed") << 0.0 << 0.0 << 0.0 << 0.0 << 1.0 << 20.0 << 200.0 << 45.0 << 100.0 << "maxAngularSpeed_deg_s" << "45.000 deg/s, the limit is 30.000 deg/s";
        QTest::newRow("angular accel") << 0.0 << 0.0 << 0.0 << 0.0 << 1.0 << 20.0 << 200.0 << 20.0 << 300.0 << "maxAngularAccel_deg_s2" << "300.000 deg/s^2, the limit is 200.000 deg/s^2";
        QTest::newRow("zero speed") << 0.0 << 0.0 << 0.0 << 1.0 << 0.0 << 0.0 << 30.0 << 20.0 << 100.0 << "speed" << "must be positive";
        // Allowed at the bounds: the paper's moves.
        QTest::newRow("insertion at 10 mm/s") << 0.0 << 0.0 << 0.0 << 9.5 << 0.0 << 10.0 << 30.0 << 20.0 << 100.0 << "" << "";
        QTest::newRow("approach at 20 mm/s") << -10.0 << 2.0 << 0.0 << 0.0 << -2.0 << 20.0 << 200.0 << 20.0 << 100.0 << "" << "";
        QTest::newRow("probe at the box edge") << 2.5 << 10.0 << 0.0 << 2.5 << 0.0 << 2.0 << 20.0 << 20.0 << 100.0 << "" << "";
    }
    void eachLimitRefusesNamingIt() {
        QFETCH(double, fromZ);
        QFETCH(double, toX);
        QFETCH(double, toY);
        QFETCH(double, toZ);
        QFETCH(double, toRotZ_deg);
        QFETCH(double, speed);
        QFETCH(double, accel);
        QFETCH(double, angularSpeed);
        QFETCH(double, angularAccel);
        QFETCH(QString, limit);
        QFETCH(QString, values);
        const SafetyEnvelope envelope(SafetyLimits{}, start());
        MoveRequest m;
        m.from = at(0.0, 0.0, fromZ);
        m.to = at(toX, toY, toZ);
        m.to.rotation = Eigen::AngleAxisd(toRotZ_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        m.speed = {speed, accel, angularSpeed, angularAccel};
        const SafetyVerdict v = envelope.check(m);
        QCOMPARE(v.allowed, limit.isEmpty());
        if (limit.isEmpty()) {
            QVERIFY(v.reason.empty());
            return;
        }
        const QString reason = QString::fromStdString(v.reason);
        QVERIFY2(reason.startsWith("safety envelope: " + limit + ":"), qPrintable(reason));
        QVERIFY2(reason.contains(values), qPrintable(reason));
    }

    void badLimitsAreRejectedNamingTheField() {
        SafetyLimits l;
        l.maxInsertionSpeed_mm_s = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SafetyEnvelope{l});
        try {
            SafetyEnvelope e(l);
        } catch (const std::invalid_argument& e) {
            QVERIFY(std::string(e.what()).find("maxInsertionSpeed_mm_s") != std::string::npos);
        }
    }

    void defaultsAreTheIssuesAndTheVirtualCellsAbortSitsAboveItsForces() {
        const SafetyLimits real;
        QCOMPARE(real.abortForce_N, 60.0);
        QCOMPARE(real.abortTorque_Nm, 3.0);
        QCOMPARE(real.maxInsertionSpeed_mm_s, 10.0);
        QCOMPARE(real.watchdogTimeout_ms, 100.0);
        const SafetyLimits virt = virtualCellSafetyLimits();
        const TrialProcedureSettings procedure;
        QVERIFY(virt.abortForce_N > procedure.forceLimit_N); // the procedure's own stop ends contact moves first
        QVERIFY(virt.abortForce_N < 300.0);                  // inside the FT300's range
        QCOMPARE(safetyLimitsTable(virt).size(), size_t(18));
        QCOMPARE(safetyLimitsTable(virt)[10].key, std::string("abortForce_N"));
        QCOMPARE(safetyLimitsTable(virt)[10].value, 200.0);
    }

    void everyLimitIsDescribedOnceWithARangeItsDefaultsKeep() {
        QCOMPARE(safetyLimitSpecs().size(), size_t(18));
        for (const SafetyLimits& limits : {SafetyLimits{}, virtualCellSafetyLimits()}) {
            checkSafetyLimits(limits); // the defaults are plausible
            for (const SafetyLimitSpec& spec : safetyLimitSpecs())
                QVERIFY2(safetyLimitProblem(spec, safetyLimitValue(limits, spec)).empty(), spec.key);
        }
        QCOMPARE(safetyLimitsTable(SafetyLimits{})[10].range, std::string("(0, 300) N"));
        QCOMPARE(safetyLimitsTable(SafetyLimits{})[17].range, std::string("[20, 1000] ms"));
        SafetyLimits l;
        l.abortTorque_Nm = 30.0; // the FT300's full range: a saturated reading, never an abort
        try {
            checkSafetyLimits(l);
            QFAIL("an abort at the sensor's range was accepted");
        } catch (const std::invalid_argument& e) {
            QCOMPARE(std::string(e.what()).substr(0, 38), std::string("abortTorque_Nm: must be in (0, 30) N m"));
        }
    }

    void recoveryStepsAndRetriesAboveTheirBoundsAreRefused() {
        const SafetyEnvelope envelope(SafetyLimits{}, start());
        snapid::MotionStep shift;
        shift.kind = snapid::MotionKind::Shift;
        shift.description = "shift";
        shift.dx_mm = -2.0;
        shift.dthetaZ_deg = 2.0;
        QVERIFY(envelope.checkRecoveryStep(shift).allowed);
        shift.dx_mm = -2.5;
        SafetyVerdict v = envelope.checkRecoveryStep(shift);
        QVERIFY(!v.allowed);
        QVERIFY2(v.reason.find("maxRecoveryStepX_mm") != std::string::npos && v.reason.find("2.500 mm, the limit is 2.000 mm") != std::string::npos, v.reason.c_str());
        shift.dx_mm = 1.0;
        shift.dthetaZ_deg = -3.0;
        v = envelope.checkRecoveryStep(shift);
        QVERIFY2(!v.allowed && v.reason.find("maxRecoveryStepTheta_deg") != std::string::npos, v.reason.c_str());
        QVERIFY(envelope.checkRetries(3).allowed);
        QVERIFY(!envelope.checkRetries(4).allowed);

        // The recovery runner asks the envelope before any motion.
        auto cell = std::make_unique<VirtualCell>();
        RecoveryRunSettings settings;
        settings.recovery.maxRetries = 5;
        const Eigen::Vector3d before = cell->safeArm().tcpPose().position_mm;
        try {
            runRecovery(cell->devices(), snapid::Model{}, offset(1.5, 0.0), 7, settings);
            QFAIL("5 retries were not refused");
        } catch (const ArmError& e) {
            QVERIFY2(std::string(e.what()).find("maxRetries: the recovery asks for 5 retries, the limit is 3") != std::string::npos, e.what());
        }
        QVERIFY(cell->safeArm().tcpPose().position_mm.isApprox(before));
        QVERIFY(!cell->safeArm().needsUser());
    }
};

QTEST_APPLESS_MAIN(TestCellSafetyLimits)
#include "tst_cell_safety_limits.moc"
