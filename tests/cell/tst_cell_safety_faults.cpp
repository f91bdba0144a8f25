// SPDX-License-Identifier: Apache-2.0
// A failing or stalled device latches the safe arm: an error or a stop of the wrapped arm, a
// protective stop, a sensor whose stream stalls or goes quiet during a motion (the watchdog), a
// saturated sensor, and a fault a driver reports during a motion, each with its cause.
#include "SafetyFixtures.h"

#include "cell/SafeRobotArm.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"

#include <QTest>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

using namespace snapid::cell;
using namespace snapid::cell::safety_test;
using namespace snapid::protocol;

namespace {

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

} // namespace

class TestCellSafetyFaults : public QObject {
    Q_OBJECT

private slots:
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

    void aDeviceFaultLatchesWithItsCause() {
        auto cell = std::make_unique<VirtualCell>();
        FaultyArm faulty(cell->arm(), 1, FaultyArm::Fault::ProtectiveStop);
        SafeRobotArm arm(faulty, cell->sensor(), SafetyEnvelope(virtualCellSafetyLimits(), start()));
        arm.moveToStartPose(offset(0.0, 0.0), linear(20.0, 200.0));
        QVERIFY_THROWS_EXCEPTION(SafetyStop, arm.moveRelative(down(-1.0), linear(5.0)));
        QCOMPARE(arm.safetyStop()->cause, SafetyStopCause::ProtectiveStop);
        QCOMPARE(safetyStopCauseKey(arm.safetyStop()->cause), std::string_view("protective-stop"));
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
};

QTEST_APPLESS_MAIN(TestCellSafetyFaults)
#include "tst_cell_safety_faults.moc"
