// SPDX-License-Identifier: Apache-2.0
// The safety envelope: every limit refuses with a message naming it, the force/torque abort backs
// off and latches until acknowledge(), a failing or stalled device latches, recovery steps and
// retries above their bounds are refused, and a campaign through the envelope still gives the data.
#include "cell/Campaign.h"
#include "cell/OffsetPlan.h"
#include "cell/RecoveryRunner.h"
#include "cell/SafeRobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"

#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Geometry>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <numbers>
#include <memory>
#include <optional>

using namespace snapid::cell;
using namespace snapid::protocol;
namespace fs = std::filesystem;

namespace {

PoseOffset offset(double dx, double dth) {
    PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

RelativeMove down(double dz) {
    RelativeMove m;
    m.dz_mm = dz;
    return m;
}

MotionSpeed linear(double speed_mm_s, double accel_mm_s2 = 30.0) {
    MotionSpeed s;
    s.speed_mm_s = speed_mm_s;
    s.accel_mm_s2 = accel_mm_s2;
    return s;
}

// The nominal start pose of the virtual cell: 3.3 mm above the rim.
TaskPose start() {
    TaskPose p;
    p.position_mm = Eigen::Vector3d(0.0, 0.0, -3.3);
    return p;
}

TaskPose at(double x, double y, double zFromStart) {
    TaskPose p = start();
    p.position_mm += Eigen::Vector3d(x, y, zFromStart);
    return p;
}

// A wrapped arm that fails the way a real one does: the n-th relative move throws (a lost
// connection) or ends Stopped without being asked (a protective stop).
class FaultyArm final : public RobotArm {
public:
    enum class Fault { Throw, StopByItself, ProtectiveStop };
    FaultyArm(RobotArm& arm, int failAt, Fault fault) : _arm(arm), _failAt(failAt), _fault(fault) {}
    MoveReport moveToStartPose(const PoseOffset& o, const MotionSpeed& s) override { return _arm.moveToStartPose(o, s); }
    MoveReport moveRelative(const RelativeMove& d, const MotionSpeed& s, const StopCondition& c = {}) override {
        if (++_calls == _failAt) {
            if (_fault == Fault::Throw) throw ArmError("ur3: connection to 127.0.0.1:30002 lost");
            if (_fault == Fault::ProtectiveStop) throw DeviceFault(SafetyStopCause::ProtectiveStop, "protective stop during the streamed move");
            return {MoveEnd::Stopped, 0.0};
        }
        return _arm.moveRelative(d, s, c);
    }
    void hold(double seconds) override { _arm.hold(seconds); }
    void stop() override { _arm.stop(); }
    TaskPose tcpPose() const override { return _arm.tcpPose(); }
    std::array<double, 6> jointAngles() const override { return _arm.jointAngles(); }
    int calls() const { return _calls; }

private:
    RobotArm& _arm;
    int _failAt;
    Fault _fault;
    int _calls = 0;
};

// A sensor whose stream stopped: the clock runs on, the last sample stays.
class StalledSensor final : public ForceSensor {
public:
    explicit StalledSensor(ForceSensor& s) : _s(s) {}
    void zero() override { _s.zero(); }
    Subscription subscribe(SampleCallback c) override { return _s.subscribe(std::move(c)); }
    void unsubscribe(Subscription id) override { _s.unsubscribe(id); }
    double now_s() const override { return _s.now_s() + (stalled ? 0.25 : 0.0); }
    SensorSample lastSample() const override { return _s.lastSample(); }
    bool stalled = false;

private:
    ForceSensor& _s;
};

// A sensor that goes quiet (no more samples, the last one stays, the clock runs on) or reads
// saturated from a moment on, while the world keeps moving: what a stalled stream or an overload
// looks like to the safe arm.
class FailingSensor final : public ForceSensor {
public:
    explicit FailingSensor(ForceSensor& s) : _s(s) {}
    void zero() override { _s.zero(); }
    Subscription subscribe(SampleCallback c) override {
        return _s.subscribe([this, c](const SensorSample& sample) {
            if (quiet) return;
            SensorSample out = sample;
            out.saturated = saturated.load();
            c(out);
        });
    }
    void unsubscribe(Subscription id) override { _s.unsubscribe(id); }
    double now_s() const override { return _s.now_s(); }
    SensorSample lastSample() const override {
        std::lock_guard<std::mutex> lock(_frozenMutex);
        return quiet ? _frozen : _s.lastSample();
    }
    std::string name() const override { return "FT300 test double"; }
    /// Goes quiet now; returns the time of the last sample the arm will see.
    double goQuiet() {
        std::lock_guard<std::mutex> lock(_frozenMutex);
        _frozen = _s.lastSample();
        quiet = true;
        return _frozen.t_s;
    }
    std::atomic<bool> quiet{false};
    std::atomic<bool> saturated{false};

private:
    ForceSensor& _s;
    mutable std::mutex _frozenMutex;
    SensorSample _frozen;
};

VirtualCellOptions realTime() {
    VirtualCellOptions o;
    o.pacing = Pacing::RealTime; // the world unlocks between chunks: other threads see it move
    return o;
}

CampaignPlan smallPlan() {
    CampaignSettings s;
    s.patterns = {offset(0.0, 0.0), offset(2.0, 0.0), offset(0.0, -2.0), offset(-1.5, 1.5)}; // success and jams
    s.seed = 5;
    return makeCampaignPlan(s, PartDescription::fourHookBox());
}

void compareDatasets(const snapid::Dataset& a, const snapid::Dataset& b) {
    QCOMPARE(a.trials.size(), b.trials.size());
    for (size_t i = 0; i < a.trials.size(); ++i) {
        QCOMPARE(a.trials[i].id, b.trials[i].id);
        QCOMPARE(a.trials[i].state, b.trials[i].state);
        QCOMPARE(a.trials[i].outcome, b.trials[i].outcome);
        QCOMPARE(a.trials[i].phases.size(), b.trials[i].phases.size());
        for (const auto& [phase, profile] : a.trials[i].phases) {
            const snapid::Profile& other = b.trials[i].phases.at(phase);
            QCOMPARE(profile.t, other.t);
            for (int c = 0; c < 6; ++c) QCOMPARE(profile.channels[c], other.channels[c]);
        }
    }
}

} // namespace

class TestCellSafety : public QObject {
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

    void anErrorFromTheWrappedArmLatches() {
        auto cell = std::make_unique<VirtualCell>();
        FaultyArm faulty(cell->arm(), 2, FaultyArm::Fault::Throw);
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        arm.moveRelative(down(-1.0), linear(5.0));
        try {
            arm.moveRelative(down(-1.0), linear(5.0));
            QFAIL("the lost connection was not reported");
        } catch (const SafetyStop& e) {
            QVERIFY2(std::string(e.what()).find("connection to 127.0.0.1:30002 lost") != std::string::npos, e.what());
        }
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::ArmFault);
        // The wrapped arm works again (reconnected), but motion waits for the user.
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        QCOMPARE(faulty.calls(), 2);
        arm.acknowledge();
        arm.moveRelative(down(-1.0), linear(5.0));
        QCOMPARE(faulty.calls(), 3);
    }

    void aStopTheArmMadeByItselfLatchesAUsersStopDoesNot() {
        auto cell = std::make_unique<VirtualCell>();
        FaultyArm faulty(cell->arm(), 1, FaultyArm::Fault::StopByItself); // a protective stop
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::ArmStopped);
        arm.acknowledge();
        // reportFault (a driver's protective stop, the UI's emergency stop) latches from outside.
        arm.reportFault(SafetyStopCause::Reported, "ur3: protective stop");
        QVERIFY(arm.needsUser());
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.hold(0.1));
    }

    void aStalledSensorLatchesBeforeTheArmMoves() {
        auto cell = std::make_unique<VirtualCell>();
        StalledSensor sensor(cell->sensor());
        SafeRobotArm arm(cell->arm(), sensor, SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        const Eigen::Vector3d before = arm.tcpPose().position_mm;
        sensor.stalled = true;
        try {
            arm.moveRelative(down(-1.0), linear(5.0));
            QFAIL("the stalled stream was not detected");
        } catch (const SafetyStop& e) {
            const std::string what = e.what(); // 250 ms minus the age of the last sample (< 10 ms)
            QVERIFY2(what.find("watchdogTimeout_ms: the force sensor: the newest sample is 24") != std::string::npos ||
                         what.find("the newest sample is 250.0 ms") != std::string::npos, e.what());
            QVERIFY2(what.find("ms old, the limit is 100 ms (before a relative move)") != std::string::npos, e.what());
        }
        QVERIFY(arm.tcpPose().position_mm.isApprox(before));
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::SensorStalled);
        sensor.stalled = false;
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        arm.acknowledge();
        arm.moveRelative(down(-1.0), linear(5.0));
    }

    void theWatchdogStopsAMotionWhoseSensorGoesQuiet() {
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, realTime());
        FailingSensor sensor(cell->sensor());
        SafeRobotArm arm(cell->arm(), sensor, SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        const double z0 = arm.tcpPose().position_mm.z();
        std::atomic<double> lastSample_s{0.0};
        std::thread fault([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(300));
            lastSample_s = sensor.goQuiet();
        });
        std::string what;
        try {
            arm.moveRelative(down(-10.0), linear(5.0, 200.0)); // 2 s up, no force stop: only the watchdog ends it
            QFAIL("the quiet sensor did not stop the move");
        } catch (const SafetyStop& e) {
            what = e.what();
        }
        fault.join();
        QVERIFY2(what.find("watchdogTimeout_ms: FT300 test double: the newest sample is") != std::string::npos, what.c_str());
        QVERIFY2(what.find("backed off") == std::string::npos, what.c_str()); // a blind sensor: no further motion
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::SensorStalled);
        // At rest 100 ms after the last sample plus the watchdog's tick and the deceleration
        // (5 mm/s at 200 mm/s^2: 25 ms); the rest of the margin is a loaded machine's scheduling.
        const double stopped_s = cell->sensor().now_s() - lastSample_s.load();
        QVERIFY2(stopped_s > 0.1 && stopped_s < 0.1 + 0.025 + 0.06, qPrintable(QString::number(stopped_s)));
        QVERIFY(z0 - arm.tcpPose().position_mm.z() < 3.0); // far from the 10 mm the move asked for
    }

    void aSaturatedSensorStopsAndBacksOff() {
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, realTime());
        FailingSensor sensor(cell->sensor());
        SafeRobotArm arm(cell->arm(), sensor, SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        std::thread fault([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            sensor.saturated = true;
        });
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-5.0), linear(5.0, 200.0)));
        fault.join();
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::SensorSaturated);
        QVERIFY2(arm.safetyStop()->reason.find("FT300 test double: a channel reads its full range") != std::string::npos,
                 arm.safetyStop()->reason.c_str());
        QVERIFY2(arm.safetyStop()->reason.find("backed off 2.0 mm") != std::string::npos, arm.safetyStop()->reason.c_str());
    }

    void aFaultReportedDuringAMotionEndsItWithThatCause() {
        auto cell = std::make_unique<VirtualCell>(PartDescription::fourHookBox(), VirtualCellSettings{}, realTime());
        SafeRobotArm& arm = cell->safeArm();
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        std::thread driver([&] { // a sensor driver's I/O thread
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            arm.reportFault(SafetyStopCause::SensorDropped, "FT300 via URCap at 127.0.0.1:63351: connection closed by the robot");
        });
        try {
            arm.moveRelative(down(-10.0), linear(5.0, 200.0));
            QFAIL("the reported fault did not end the move");
        } catch (const SafetyStop& e) {
            QVERIFY2(std::string(e.what()).find("safety stop: FT300 via URCap at 127.0.0.1:63351: connection closed") == 0, e.what());
        }
        driver.join();
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::SensorDropped);
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.hold(0.05));
    }

    void aDeviceFaultLatchesWithItsCause() {
        auto cell = std::make_unique<VirtualCell>();
        FaultyArm faulty(cell->arm(), 1, FaultyArm::Fault::ProtectiveStop);
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::ProtectiveStop);
        QCOMPARE(safetyStopCauseKey(arm.safetyStop()->cause), std::string_view("protective-stop"));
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

    void aCampaignThroughTheEnvelopeGivesTheSameLoadableDataset() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const CampaignPlan plan = smallPlan();
        {
            auto bare = std::make_unique<VirtualCell>();
            runCampaign({bare->arm(), bare->sensor(), bare->fixture()}, root / "bare", plan);
        }
        auto cell = std::make_unique<VirtualCell>();
        const CampaignResult r = runCampaign(cell->devices(), root / "safe", plan);
        QCOMPARE(r.written, 4);
        QVERIFY(!cell->safeArm().needsUser());
        const snapid::Dataset safe = snapid::loadDataset(root / "safe");
        QCOMPARE(safe.trials.size(), size_t(4));
        QVERIFY(safe.trials[0].hasPhase(snapid::Phase::ProbePx));
        compareDatasets(safe, snapid::loadDataset(root / "bare"));
    }

    void aSafetyStopPausesTheCampaignKeepingWhatWasCollected() {
        QTemporaryDir dir;
        const fs::path root = dir.path().toStdString();
        const CampaignPlan plan = smallPlan();
        {
            auto reference = std::make_unique<VirtualCell>();
            runCampaign(reference->devices(), root / "reference", plan);
        }
        auto cell = std::make_unique<VirtualCell>();
        // A trial with probing makes 8 relative moves: the 20th is in the third trial.
        FaultyArm faulty(cell->arm(), 20, FaultyArm::Fault::Throw);
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        const CellDevices devices{arm, cell->sensor(), cell->fixture()};
        QVERIFY_THROWS_EXCEPTION(SafetyStop, runCampaign(devices, root / "paused", plan));
        QCOMPARE(snapid::loadDataset(root / "paused").trials.size(), size_t(2));
        // Resuming without the user's acknowledgement moves nothing and adds nothing.
        QVERIFY_THROWS_EXCEPTION(SafetyStop, resumeCampaign(devices, root / "paused"));
        QCOMPARE(faulty.calls(), 20);
        QCOMPARE(snapid::loadDataset(root / "paused").trials.size(), size_t(2));
        arm.acknowledge();
        const CampaignResult r = resumeCampaign(devices, root / "paused");
        QCOMPARE(r.resumed, 2);
        QCOMPARE(r.written, 2);
        compareDatasets(snapid::loadDataset(root / "paused"), snapid::loadDataset(root / "reference"));
    }
};

QTEST_APPLESS_MAIN(TestCellSafety)
#include "tst_cell_safety.moc"
