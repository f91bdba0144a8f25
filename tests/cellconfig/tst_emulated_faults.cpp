// SPDX-License-Identifier: Apache-2.0
// End to end through the wire-level emulators (`snapid emulate ur3`, its URCap stream and its
// serial pty): every fault the emulators inject stops `snapid run` / `snapid collect` with a line
// naming the cause, exit status 1; a sensor that goes quiet or away mid-insertion or mid-probe is
// stopped within the watchdog plus the controller's cycles, measured on the emulator's own clock
// from the fault's onset to the stopl the controller runs; a campaign keeps every finished trial
// and resumes after the fault to the virtual cell's dataset.
#include "EmulatedCellProcess.h"

#include <QtTest>

using namespace snapid::tests;

namespace {

constexpr double kWatchdog_ms = 100.0; // SafetyLimits' default, as on a real cell
constexpr double kCycle_ms = 8.0;      // the CB3 controller the emulator plays
// Detection (the watchdog) plus one cycle to the stop command plus one for the controller to run
// its stopl; 50 ms more for two processes on a loaded 2-core machine (the real figures are
// printed and tabled in docs/safety.md).
constexpr double kStopBound_ms = kWatchdog_ms + 2.0 * kCycle_ms + 50.0;

const QStringList kPlan = {"--plan", "random", "--count", "3", "--seed", "5"};

QString sensorName(SensorLinkKind link, const Emulator& e) {
    return link == SensorLinkKind::Urcap ? QString("FT300 via URCap at 127.0.0.1:%1").arg(e.ports["URCap"])
                                         : "FT300 on " + e.serialPty;
}

} // namespace

Q_DECLARE_METATYPE(SensorLinkKind)

class TestEmulatedFaults : public QObject {
    Q_OBJECT
    QTemporaryDir _models;
    QString _model;

private slots:
    void initTestCase() {
        const QString training = _models.filePath("training");
        _model = _models.filePath("model.json");
        QCOMPARE(run({"simulate", "-o", training, "--count", "131"}).exitCode, 0);
        QCOMPARE(run({"train", training, "-o", _model}).exitCode, 0);
    }

    // The issue's scenario and its siblings: `snapid run` at offset 1.5,-1.5, the stream silent
    // or gone during the assembly motion (from 0.6 s to 2.9 s of the run) or the probing (2.9 s
    // to 7.9 s). Fault times count from the sensor stream's start, just before the run starts.
    void aRunStopsWithinTheWatchdogNamingTheSensor_data() {
        QTest::addColumn<QStringList>("faults");
        QTest::addColumn<SensorLinkKind>("link");
        QTest::addColumn<QString>("phase"); // the last step printed before the stop
        QTest::addColumn<double>("bound_ms");
        const auto urcap = SensorLinkKind::Urcap;
        const auto serial = SensorLinkKind::Serial;
        const QStringList pty{"--ft300-pty"};
        QTest::newRow("URCap stall mid-insertion") << QStringList{"--sensor-stall-after", "1.2"} << urcap << "approach" << kStopBound_ms;
        QTest::newRow("URCap stall mid-probe") << QStringList{"--sensor-stall-after", "5.0"} << urcap << "identify" << kStopBound_ms;
        QTest::newRow("serial stall mid-insertion") << pty + QStringList{"--sensor-stall-after", "1.2"} << serial << "approach" << kStopBound_ms;
        QTest::newRow("serial stall mid-probe") << pty + QStringList{"--sensor-stall-after", "5.0"} << serial << "identify" << kStopBound_ms;
        // A closed connection is seen at once: one cycle to the command, one to the stopl.
        QTest::newRow("URCap drop mid-insertion") << QStringList{"--sensor-drop-after", "1.2"} << urcap << "approach" << 2.0 * kCycle_ms + 50.0;
        QTest::newRow("serial hang-up mid-probe") << pty + QStringList{"--sensor-drop-after", "5.0"} << serial << "identify" << 2.0 * kCycle_ms + 50.0;
    }
    void aRunStopsWithinTheWatchdogNamingTheSensor() {
        QFETCH(QStringList, faults);
        QFETCH(SensorLinkKind, link);
        QFETCH(QString, phase);
        QFETCH(double, bound_ms);
        Emulator e;
        QVERIFY(e.start(faults, "1"));
        QTemporaryDir dir;
        const Result r = run({"run", "--cell", writeCell(dir, e, kWatchdog_ms, link), "--model", _model, "--offset", "1.5,-1.5"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("snapid run: safety stop: ") && r.err.contains(sensorName(link, e)), qPrintable(r.err));
        const QStringList steps = r.out.split('\n', Qt::SkipEmptyParts);
        QVERIFY2(!steps.isEmpty() && steps.last().contains("] " + phase), qPrintable(r.out));
        // The emulator logs the stopl when its controller runs it, which can be a cycle after the
        // CLI has ended (the stop program outlives the connection, as on a real controller).
        std::optional<double> stop_ms;
        for (int i = 0; i < 100 && !(stop_ms = e.faultToStopl_ms()); ++i) QTest::qWait(20);
        QVERIFY2(stop_ms.has_value(), qPrintable(e.logText().right(900)));
        qInfo("%s: fault onset -> stopl %.1f ms (%s)", QTest::currentDataTag(), *stop_ms,
              qPrintable(r.err.section("snapid run: ", 1).trimmed()));
        QVERIFY2(*stop_ms <= bound_ms, qPrintable(QString::number(*stop_ms)));
    }

    // Every other fault option: `snapid collect` pauses with the cause, keeps what it collected,
    // and `--resume` on a sound cell completes the virtual cell's dataset.
    void aCampaignPausesOnEveryFaultAndResumes_data() {
        QTest::addColumn<QStringList>("faults");
        QTest::addColumn<SensorLinkKind>("link");
        QTest::addColumn<QString>("cause");
        const auto urcap = SensorLinkKind::Urcap;
        const auto serial = SensorLinkKind::Serial;
        const QStringList pty{"--ft300-pty"};
        // Whichever sees a silent stream first words it: the link's stall timer or the arm's watchdog.
        QTest::newRow("URCap stall") << QStringList{"--sensor-stall-after", "7"} << urcap
                                     << R"(FT300 via URCap at [0-9.:]+: (stream stalled: no data for|the newest sample is))";
        QTest::newRow("serial drop") << pty + QStringList{"--sensor-drop-after", "7"} << serial << "the serial port went away";
        QTest::newRow("URCap saturated") << QStringList{"--sensor-saturate"} << urcap << "a channel reads its full range";
        QTest::newRow("serial saturated") << pty + QStringList{"--sensor-saturate"} << serial << "a channel reads its full range";
        QTest::newRow("URCap bad tuples") << QStringList{"--sensor-bad-crc-every", "5"} << urcap << "malformed tuples or bursts of line noise";
        QTest::newRow("URCap line noise") << QStringList{"--sensor-garbage-every", "5"} << urcap << "malformed tuples or bursts of line noise";
        QTest::newRow("serial bad CRC") << pty + QStringList{"--sensor-bad-crc-every", "5"} << serial << "frames with a wrong CRC";
        QTest::newRow("protective stop") << QStringList{"--protective-stop-after", "1"} << urcap << "protective stop";
        QTest::newRow("emergency stop") << QStringList{"--emergency-stop-after", "1"} << urcap << "emergency stop";
        QTest::newRow("RTDE stall") << QStringList{"--stall-rtde-after", "4"} << urcap << "RTDE stream stalled";
        QTest::newRow("robot connection drop") << QStringList{"--drop-after", "4"} << urcap << "closed the connection";
    }
    void aCampaignPausesOnEveryFaultAndResumes() {
        QFETCH(QStringList, faults);
        QFETCH(SensorLinkKind, link);
        QFETCH(QString, cause);
        QTemporaryDir dir;
        const QString emulated = dir.filePath("emulated");
        {
            Emulator e;
            QVERIFY(e.start(faults));
            const Result stopped = run(QStringList{"collect", "--cell", writeCell(dir, e, kWatchdog_ms, link), "-o", emulated} + kPlan);
            QCOMPARE(stopped.exitCode, 1);
            QVERIFY2(stopped.err.contains("snapid collect: safety stop: ") && stopped.err.contains(QRegularExpression(cause)),
                     qPrintable(stopped.err.right(600)));
            qInfo("%s: %d of 3 trials kept: %s", QTest::currentDataTag(), static_cast<int>(trialsOf(emulated).size()),
                  qPrintable(stopped.err.section("snapid collect: ", 1).trimmed()));
        }
        const int kept = static_cast<int>(trialsOf(emulated).size());
        QVERIFY(kept < 3);
        Emulator sound;
        QVERIFY(sound.start(link == SensorLinkKind::Serial ? QStringList{"--ft300-pty"} : QStringList{}));
        const Result resumed = run({"collect", "--cell", writeCell(dir, sound, kWatchdog_ms, link), "-o", emulated, "--resume"});
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
        QVERIFY2(resumed.out.contains(QString("(%1 already there, 3 in the plan").arg(kept)), qPrintable(resumed.out));
        const QString virtualCell = dir.filePath("virtual");
        QCOMPARE(run(QStringList{"simulate", "-o", virtualCell} + kPlan).exitCode, 0);
        QCOMPARE(trialsOf(emulated), trialsOf(virtualCell));
    }
};

QTEST_GUILESS_MAIN(TestEmulatedFaults)
#include "tst_emulated_faults.moc"
