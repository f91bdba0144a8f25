// SPDX-License-Identifier: Apache-2.0
// The virtual cell behind the RobotArm / ForceSensor / CellFixture interfaces: stop conditions,
// pacing, the trial procedure through the safety envelope, and batch simulation.
#include "cell/BatchSimulation.h"
#include "cell/CellTrial.h"
#include "cell/VirtualCell.h"

#include <QTest>

#include <chrono>
#include <cmath>
#include <thread>

using namespace snapid::cell;
using namespace snapid::protocol;
using snapid::Phase;

namespace {

PoseOffset offset(double dx, double dth) {
    PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

bool sameProfile(const snapid::Profile& a, const snapid::Profile& b) {
    return a.t == b.t && a.channels == b.channels;
}

RelativeMove down(double dz) {
    RelativeMove m;
    m.dz_mm = dz;
    return m;
}

double wallSeconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

} // namespace

class TestCellDevices : public QObject {
    Q_OBJECT
private slots:
    // The envelope only watches: a trial through devices() (what campaigns, simulatePlan and
    // the recovery runner use) equals the one on the bare arm (what diagnostics may use).
    void theSafetyEnvelopeDoesNotChangeATrial_data() {
        QTest::addColumn<double>("dx");
        QTest::addColumn<double>("dth");
        QTest::addColumn<bool>("probing");
        QTest::addColumn<int>("completion");
        QTest::newRow("success") << 0.5 << -0.5 << true << 0;
        QTest::newRow("dx jam") << 1.5 << 0.0 << true << 0;
        QTest::newRow("dtheta jam") << -0.5 << 2.0 << true << 0;
        QTest::newRow("combined jam, probe-pose completion") << -2.0 << -1.0 << true << 1;
        QTest::newRow("no probing, success") << 0.0 << 0.0 << false << 0;
        QTest::newRow("no probing, jam") << 2.0 << 2.0 << false << 0;
    }
    void theSafetyEnvelopeDoesNotChangeATrial() {
        QFETCH(double, dx);
        QFETCH(double, dth);
        QFETCH(bool, probing);
        QFETCH(int, completion);
        TrialProcedureSettings s;
        s.probing = probing;
        s.completionStart = completion ? CompletionStart::ProbePose : CompletionStart::StartPose;
        const std::uint64_t seed = 17;
        VirtualCell bare;
        const RecordedTrial expected = runTrial({bare.arm(), bare.sensor(), bare.fixture()}, "x1", offset(dx, dth), seed, s);
        VirtualCell guarded;
        const RecordedTrial got = runTrial(guarded.devices(), "x1", offset(dx, dth), seed, s);
        QCOMPARE(got.trial.phases.size(), expected.trial.phases.size());
        for (const auto& [phase, profile] : expected.trial.phases)
            QVERIFY2(sameProfile(got.trial.phase(phase), profile), phaseKey(phase).data());
        QCOMPARE(*got.trial.outcome, *expected.trial.outcome);
        QCOMPARE(got.trial.state, expected.trial.state);
        QCOMPARE(got.seated, expected.seated);
        QCOMPARE(got.peakFz_N, expected.peakFz_N);
        QCOMPARE(got.assemblyPeakFz_N, expected.assemblyPeakFz_N);
        QCOMPARE(got.completionStoppedOnForce, expected.completionStoppedOnForce);
        QVERIFY(sameProfile(got.completion, expected.completion));
    }

    // simulatePlan (parallel, a cell per trial) gives the trials of runTrial run one after the
    // other on one cell, for any thread count.
    void batchSimulationEqualsTrialsRunOneByOne() {
        std::vector<PlannedTrial> plan;
        const double offsets[][2] = {{0.5, -0.5}, {1.5, 0.0}, {-0.5, 2.0}, {-2.0, -1.0}};
        for (int k = 0; k < 4; ++k)
            plan.push_back({"b" + std::to_string(k), offset(offsets[k][0], offsets[k][1]), mixSeed(3, k)});
        VirtualCell cell;
        for (int threads : {1, 2}) {
            const snapid::Dataset d = simulatePlan(plan, "batch", {}, PartDescription::fourHookBox(), threads);
            QCOMPARE(int(d.trials.size()), 4);
            for (size_t k = 0; k < plan.size(); ++k) {
                const RecordedTrial one = runTrial(cell.devices(), plan[k].id, plan[k].offset, plan[k].seed);
                QCOMPARE(d.trials[k].id, one.trial.id);
                QCOMPARE(d.trials[k].state, one.trial.state);
                QCOMPARE(*d.trials[k].outcome, *one.trial.outcome);
                for (Phase p : snapid::kAllPhases) QVERIFY(sameProfile(d.trials[k].phase(p), one.trial.phase(p)));
            }
        }
    }

    void aTrialDependsOnlyOnItsSeed() {
        VirtualCell cell;
        const CellDevices d{cell.arm(), cell.sensor(), cell.fixture()};
        runTrial(d, "a", offset(2.0, -2.0), 5);
        runTrial(d, "b", offset(0.0, 1.0), 6);
        const RecordedTrial late = runTrial(d, "c", offset(1.0, 0.5), 7);
        VirtualCell fresh;
        const RecordedTrial alone = runTrial({fresh.arm(), fresh.sensor(), fresh.fixture()}, "c", offset(1.0, 0.5), 7);
        for (Phase p : snapid::kAllPhases) QVERIFY(sameProfile(late.trial.phase(p), alone.trial.phase(p)));
        QCOMPARE(*late.trial.state, 2); // (1.0, 0.5) jams with the dx sign
    }

    void forceLimitEndsAJammedInsertion() {
        VirtualCell cell;
        cell.resetPart(1);
        cell.arm().moveToStartPose(offset(2.0, 0.0), {});
        cell.sensor().zero();
        StopCondition stop;
        stop.force_N = 40.0;
        MotionSpeed slow;
        slow.speed_mm_s = 3.0;
        slow.accel_mm_s2 = 30.0;
        const MoveReport r = cell.arm().moveRelative(down(9.5), slow, stop);
        QCOMPARE(r.end, MoveEnd::ForceLimit);
        const auto& w = cell.sensor().lastSample().wrench;
        QVERIFY(std::hypot(w[0], w[1], w[2]) >= 40.0);
        QVERIFY(std::hypot(w[0], w[1], w[2]) < 60.0); // stopped within a few samples
        QVERIFY(!cell.partSeated());
        // Stopped where the tips landed on the ridges, far above the seat (3.4 mm below the rim).
        QVERIFY(cell.arm().tcpPose().position_mm.z() < 2.0);
    }

    void timeLimitStopsTheMotion() {
        VirtualCell cell;
        cell.resetPart(1);
        cell.arm().moveToStartPose(offset(0.0, 0.0), {});
        const double z0 = cell.arm().tcpPose().position_mm.z();
        StopCondition stop;
        stop.maxDuration_s = 1.0;
        MotionSpeed slow;
        slow.speed_mm_s = 3.0;
        slow.accel_mm_s2 = 30.0;
        const MoveReport r = cell.arm().moveRelative(down(6.0), slow, stop);
        QCOMPARE(r.end, MoveEnd::TimeLimit);
        // 0.1 s ramp (0.15 mm) + 0.9 s at 3 mm/s, then a 2 ms stop: 2.85 mm.
        QVERIFY(std::abs(cell.arm().tcpPose().position_mm.z() - z0 - 2.85) < 0.01);
        QVERIFY(r.duration_s >= 1.0 && r.duration_s < 1.01);
    }

    void torqueLimitEndsAMove() {
        VirtualCell cell;
        cell.resetPart(2);
        cell.arm().moveToStartPose(offset(0.0, 2.0), {});
        cell.sensor().zero();
        StopCondition stop;
        stop.torque_Nm = 0.2; // a dtheta_z jam reaches ~0.35 N m by 150 N
        stop.force_N = 150.0;
        MotionSpeed slow;
        slow.speed_mm_s = 3.0;
        const MoveReport r = cell.arm().moveRelative(down(9.5), slow, stop);
        QCOMPARE(r.end, MoveEnd::TorqueLimit);
        const auto& w = cell.sensor().lastSample().wrench;
        QVERIFY(std::hypot(w[3], w[4], w[5]) >= 0.2);
        QVERIFY(std::hypot(w[0], w[1], w[2]) < 150.0);
    }

    void pacedRunsAtTheWallClockAndGivesTheSameTrial() {
        VirtualCell fast;
        const RecordedTrial a = runTrial({fast.arm(), fast.sensor(), fast.fixture()}, "p", offset(0.5, 0.5), 3);
        VirtualCellOptions options;
        options.pacing = Pacing::RealTime;
        options.timeScale = 40.0; // 11 s of trial in ~0.28 s
        VirtualCell paced(PartDescription::fourHookBox(), {}, options);
        const auto start = std::chrono::steady_clock::now();
        const RecordedTrial b = runTrial({paced.arm(), paced.sensor(), paced.fixture()}, "p", offset(0.5, 0.5), 3);
        const double wall = wallSeconds(start);
        const double simulated = paced.sensor().now_s();
        QVERIFY2(wall >= simulated / 40.0 * 0.98, qPrintable(QString("wall %1 s for %2 s").arg(wall).arg(simulated)));
        QVERIFY2(wall < simulated / 40.0 + 0.5, qPrintable(QString::number(wall)));
        for (Phase p : snapid::kAllPhases) QVERIFY(sameProfile(a.trial.phase(p), b.trial.phase(p)));
    }

    void stopFromAnotherThreadEndsAPacedMove() {
        VirtualCellOptions options;
        options.pacing = Pacing::RealTime;
        VirtualCell cell(PartDescription::fourHookBox(), {}, options);
        cell.resetPart(1);
        std::thread stopper([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(150));
            cell.arm().stop();
        });
        MotionSpeed slow;
        slow.speed_mm_s = 2.0; // 5 mm up: 2.5 s
        RelativeMove up = down(-5.0);
        const auto start = std::chrono::steady_clock::now();
        const MoveReport r = cell.arm().moveRelative(up, slow);
        stopper.join();
        QCOMPARE(r.end, MoveEnd::Stopped);
        QVERIFY(wallSeconds(start) < 1.0);
        QVERIFY(r.duration_s > 0.1 && r.duration_s < 0.5);
    }

    void subscribersReceiveEverySample() {
        VirtualCell cell;
        int a = 0, b = 0;
        const auto ida = cell.sensor().subscribe([&](const SensorSample&) { ++a; });
        const auto idb = cell.sensor().subscribe([&](const SensorSample&) { ++b; });
        cell.arm().hold(0.5);
        cell.sensor().unsubscribe(ida);
        cell.arm().hold(0.5);
        cell.sensor().unsubscribe(idb);
        QCOMPARE(a, 50);
        QCOMPARE(b, 100);
    }

    void unreachableMoveIsAnArmError() {
        VirtualCell cell;
        QVERIFY_THROWS_EXCEPTION(ArmError, cell.arm().moveRelative(down(-2000.0), {}));
    }
};

QTEST_APPLESS_MAIN(TestCellDevices)
#include "tst_cell_devices.moc"
