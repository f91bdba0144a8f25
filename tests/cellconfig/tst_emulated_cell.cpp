// SPDX-License-Identifier: Apache-2.0
// End to end over loopback: the real drivers (snapid devices / collect) against `snapid emulate
// ur3`. A campaign through the emulated cell gives the in-process virtual cell's states and
// outcomes for the same seed; killing the collecting process mid-campaign leaves the emulated arm
// stopped (the program's heartbeat watchdog), keeps every finished trial, and --resume completes it.
#include "EmulatedCellProcess.h"

#include <QDir>
#include <QtTest>

#include <csignal>

using namespace snapid::tests;

namespace {

// The emulator and the collector are two processes sharing a loaded CI machine with other
// suites: the sensor watchdog gets 250 ms here (its 100 ms default is tested in
// tst_emulated_faults, tst_cell_safety_faults and the driver suites), so a scheduling gap does not
// end a campaign this test is not about.
QString writeCell(const QTemporaryDir& dir, const Emulator& e) { return snapid::tests::writeCell(dir, e, 250); }

const QStringList kPlan = {"--plan", "random", "--count", "3", "--seed", "5"};

/// What a recovery run did, for comparing two cells: outcome, attempts and each decision's state.
QString recoveryOutline(const QString& json) {
    const QJsonObject run = QJsonDocument::fromJson(json.toUtf8()).object();
    // Each attempt's state, and whether the first attempt probed. Later attempts start from a
    // retreat the streamed motion ends some 10-50 um off the virtual cell's, which can move their
    // scores across the probing threshold; their states must still agree (docs/virtual-cell.md).
    QStringList states;
    for (const auto& d : run["decisions"].toArray())
        states << QString::number(d.toObject()["state"].toInt()) +
                      (states.isEmpty() && d.toObject()["probed"].toBool() ? "p" : "");
    return run["outcome"].toString() + " after " + QString::number(run["attempts"].toInt()) + ": " + states.join(",");
}

} // namespace

class TestEmulatedCell : public QObject {
    Q_OBJECT
private slots:
    void devicesReportsTheEmulatedCell() {
        Emulator e;
        QVERIFY(e.start());
        QTemporaryDir dir;
        const Result r = run({"devices", "--cell", writeCell(dir, e)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("robot: UR3 at 127.0.0.1 (SnapID emulator)"), qPrintable(r.out));
        QVERIFY(r.out.contains("RTDE v2 at 125 Hz"));
        QVERIFY(r.out.contains("modes: robot RUNNING"));
        QVERIFY(r.out.contains("zeroed wrench: Fx"));
    }

    void devicesNamesAnUnreachableRobot() {
        QTemporaryDir dir;
        QFile f(dir.filePath("cell.json"));
        f.open(QIODevice::WriteOnly);
        // Port 9 (discard) on loopback: nothing listens there.
        f.write(R"({"format": "snapid-cell", "version": 1, "kind": "ur3",
                    "robot": {"host": "127.0.0.1", "rtdePort": 9, "connectTimeout_ms": 500},
                    "sensor": {"link": "urcap", "port": 9}})");
        f.close();
        const Result r = run({"devices", "--cell", dir.filePath("cell.json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("127.0.0.1:9") && r.err.contains("refused"), qPrintable(r.err));
    }

    void campaignMatchesTheVirtualCellAndSurvivesAKilledApp() {
        Emulator e;
        QVERIFY(e.start());
        QTemporaryDir dir;
        const QString cell = writeCell(dir, e);
        const QString emulated = dir.filePath("emulated");

        // Kill -9 the collecting process as soon as its first trial is committed.
        QProcess collect;
        collect.start(kSnapid, QStringList{"collect", "--cell", cell, "-o", emulated} + kPlan);
        QVERIFY(collect.waitForStarted());
        QTRY_VERIFY_WITH_TIMEOUT(trialsOf(emulated).size() >= 1, 60000);
        QTest::qWait(800); // into the next trial's motion
        ::kill(static_cast<pid_t>(collect.processId()), SIGKILL);
        QVERIFY(collect.waitForFinished(5000));
        const int kept = static_cast<int>(trialsOf(emulated).size());
        QVERIFY(kept >= 1);
        // Nobody sends heartbeats any more: the watchdog ends the streamed motion, no program runs.
        QTRY_COMPARE_WITH_TIMEOUT(e.dashboard("running"), QString("Program running: false"), 5000);

        const Result resumed = run({"collect", "--cell", cell, "-o", emulated, "--resume"});
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
        QVERIFY(resumed.out.contains(QString("(%1 already there, 3 in the plan").arg(kept)));

        const QString virtualCell = dir.filePath("virtual");
        const Result simulated = run(QStringList{"simulate", "-o", virtualCell} + kPlan);
        QVERIFY2(simulated.exitCode == 0, qPrintable(simulated.err));
        const auto expected = trialsOf(virtualCell);
        QCOMPARE(expected.size(), 3);
        QCOMPARE(trialsOf(emulated), expected);
    }

    void recoveryRunMatchesTheVirtualCell() {
        QTemporaryDir dir;
        const QString training = dir.filePath("training");
        const QString model = dir.filePath("model.json");
        QCOMPARE(run({"simulate", "-o", training, "--count", "131"}).exitCode, 0);
        QCOMPARE(run({"train", training, "-o", model}).exitCode, 0);

        const QStringList args = {"run", "--model", model, "--offset", "1.25,0", "--seed", "3", "--json"};
        const Result onVirtual = run(args + QStringList{"--cell", "virtual"});
        QVERIFY2(onVirtual.exitCode == 0, qPrintable(onVirtual.err));
        const QString expected = recoveryOutline(onVirtual.out);
        QVERIFY2(expected.startsWith("seated after "), qPrintable(expected));
        QVERIFY2(!expected.endsWith("after 1: 1"), "the case must need a recovery");

        Emulator e;
        QVERIFY(e.start({}, "1")); // identification needs the real t_span
        const Result onEmulated = run(args + QStringList{"--cell", writeCell(dir, e)});
        QVERIFY2(onEmulated.exitCode == 0, qPrintable(onEmulated.err));
        QCOMPARE(recoveryOutline(onEmulated.out), expected);
    }

    void protectiveStopPausesTheCampaignUntilTheUserUnlocks() {
        Emulator e;
        QVERIFY(e.start({"--protective-stop-above", "100"})); // the first jam trips it (once per run)
        QTemporaryDir dir;
        const QString cell = writeCell(dir, e);
        const QString emulated = dir.filePath("emulated");
        const Result stopped = run(QStringList{"collect", "--cell", cell, "-o", emulated} + kPlan);
        QCOMPARE(stopped.exitCode, 1);
        QVERIFY2(stopped.err.contains("protective stop", Qt::CaseInsensitive), qPrintable(stopped.err));
        const int kept = static_cast<int>(trialsOf(emulated).size());
        QVERIFY(kept < 3);

        // Motion never resumes without the user: resuming while the stop is active is refused.
        const Result refused = run({"collect", "--cell", cell, "-o", emulated, "--resume"});
        QCOMPARE(refused.exitCode, 1);
        QCOMPARE(static_cast<int>(trialsOf(emulated).size()), kept);

        QCOMPARE(e.dashboard("unlock protective stop"), QString("Protective stop releasing"));
        const Result resumed = run({"collect", "--cell", cell, "-o", emulated, "--resume"});
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
        const QString virtualCell = dir.filePath("virtual");
        QCOMPARE(run(QStringList{"simulate", "-o", virtualCell} + kPlan).exitCode, 0);
        QCOMPARE(trialsOf(emulated), trialsOf(virtualCell));
    }
};

QTEST_GUILESS_MAIN(TestEmulatedCell)
#include "tst_emulated_cell.moc"
