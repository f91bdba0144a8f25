// SPDX-License-Identifier: Apache-2.0
// End to end through the wire-level emulators (`snapid emulate ur3`, its URCap stream and its
// serial pty): every fault the emulators inject, mid-insertion and mid-probe, stops `snapid run`
// with a line naming the cause, exit status 1, and within its bound, measured on the emulator's
// own clock from the fault's onset to the stopl the controller runs (or, after a protective or
// emergency stop, to the host's stop program it refuses); every fault pauses a campaign, which
// keeps every finished trial and resumes after the fault to the virtual cell's dataset.
#include "EmulatedCellProcess.h"

#include <QtTest>

#include <list>
#include <memory>
#include <tuple>

using namespace snapid::tests;

namespace {

constexpr double kWatchdog_ms = 100.0; // SafetyLimits' default, as on a real cell
constexpr double kCycle_ms = 8.0;      // the CB3 controller the emulator plays
// On top of every bound for two processes on a loaded 2-core machine: the largest scheduling delay
// measured beyond the two cycles (118 ms in 20 runs at load 17-29), rounded up. Four threads of two
// processes must each get a CPU between onset and stopl; nothing in the path is left to cut
// (docs/safety.md, "What the bound is about", with the distribution).
constexpr double kLoad_ms = 120.0;
// A fault seen at once (a closed connection, a saturated or the 11th bad frame in one second, a
// safety mode in the robot's state): one cycle to the stop command, one for the controller to run it.
constexpr double kAtOnceBound_ms = 2.0 * kCycle_ms + kLoad_ms;
// A silent stream or robot link: the watchdog (the host's, or the program's heartbeat watchdog) first.
constexpr double kWatchdogBound_ms = kWatchdog_ms + kAtOnceBound_ms;
constexpr double kResumeWatchdog_ms = 500.0;
// Runs at once: they mostly wait on sockets (one by one the suite would take minutes more).
constexpr int kParallelRuns = 3;

const QStringList kPlan = {"--plan", "random", "--count", "3", "--seed", "5"};

QString sensorName(SensorLinkKind link, const Emulator& e) {
    return link == SensorLinkKind::Urcap ? QString("FT300 via URCap at 127.0.0.1:%1").arg(e.ports["URCap"])
                                         : "FT300 on " + e.serialPty;
}

/// One fault of `snapid run --offset 1.5,-1.5`: the assembly motion runs from 0.6 s to 2.9 s of
/// the run, the probing from 2.9 s to 7.9 s; sensor fault times count from the stream's start,
/// just before the run, the robot's from its first streamed motion or RTDE client.
struct RunFault {
    QString name;
    QStringList faults;
    SensorLinkKind link = SensorLinkKind::Urcap;
    QString phase;       // the last step printed before the stop
    QString cause;       // in the error line
    bool namesSensor;    // the error line names the sensor and its port
    int onsetLine = 1;   // the n-th "injected fault" line is the onset (rate faults: the 11th bad frame)
    QString stopLine;    // "stopl", or the host's refused stop program
    double bound_ms = kAtOnceBound_ms;
};

QList<RunFault> runFaults() {
    const auto urcap = SensorLinkKind::Urcap;
    const auto serial = SensorLinkKind::Serial;
    const QStringList pty{"--ft300-pty"};
    const QString stopl = "stopl", refused = "program refused: ";
    const QString insertion = "approach", probe = "identify";
    const int eleventh = 11; // more than 10 bad frames in one second trip the link
    QList<RunFault> out;
    for (const auto& [phase, at, robotAt, rateAt] :
         {std::tuple{insertion, "1.2", "1.0", "1.2"}, std::tuple{probe, "5.0", "3.5", "4.5"}}) {
        const QString where = phase == insertion ? " mid-insertion" : " mid-probe";
        const QStringList rate{"--sensor-faults-after", rateAt};
        out += {
            {"URCap stall" + where, {"--sensor-stall-after", at}, urcap, phase, "safety stop: ", true, 1, stopl, kWatchdogBound_ms},
            {"serial stall" + where, pty + QStringList{"--sensor-stall-after", at}, serial, phase, "safety stop: ", true, 1, stopl, kWatchdogBound_ms},
            {"URCap drop" + where, {"--sensor-drop-after", at}, urcap, phase, "connection closed by the robot", true, 1, stopl},
            {"serial hang-up" + where, pty + QStringList{"--sensor-drop-after", at}, serial, phase, "the serial port went away", true, 1, stopl},
            {"URCap saturated" + where, QStringList{"--sensor-saturate", "--sensor-faults-after", at}, urcap, phase, "a channel reads its full range", true, 1, stopl},
            {"serial saturated" + where, pty + QStringList{"--sensor-saturate", "--sensor-faults-after", at}, serial, phase, "a channel reads its full range", true, 1, stopl},
            {"URCap bad tuples" + where, rate + QStringList{"--sensor-bad-crc-every", "5"}, urcap, phase, "malformed tuples or bursts of line noise", true, eleventh, stopl},
            {"URCap line noise" + where, rate + QStringList{"--sensor-garbage-every", "5"}, urcap, phase, "malformed tuples or bursts of line noise", true, eleventh, stopl},
            {"serial bad CRC" + where, pty + rate + QStringList{"--sensor-bad-crc-every", "5"}, serial, phase, "frames with a wrong CRC", true, eleventh, stopl},
            {"protective stop" + where, {"--protective-stop-after", robotAt}, urcap, phase, "protective stop", false, 1, refused},
            {"emergency stop" + where, {"--emergency-stop-after", robotAt}, urcap, phase, "emergency stop", false, 1, refused},
            {"RTDE stall" + where, {"--stall-rtde-after", at}, urcap, phase, "no robot state for", false, 1, stopl, kWatchdogBound_ms},
            {"robot connections closed" + where, {"--drop-after", at}, urcap, phase, "closed the connection", false, 1, stopl, kWatchdogBound_ms},
        };
    }
    return out;
}

/// One run of `snapid run` against its own emulator, started without waiting for it.
struct RunningFault {
    const RunFault* fault = nullptr;
    std::unique_ptr<Emulator> emulator = std::make_unique<Emulator>();
    std::unique_ptr<QTemporaryDir> dir = std::make_unique<QTemporaryDir>();
    std::unique_ptr<QProcess> cli = std::make_unique<QProcess>();
    QElapsedTimer started;
};

/// A run whose fault was not what stopped it, or not in its phase, because the loaded machine held
/// a process longer than a watchdog (which then stopped the arm, as it must) or delayed the run
/// past the fault's moment: the fault was not tested, and runs once more.
bool notTested(const RunFault& f, const QString& err, const QStringList& steps, const QString& sensor) {
    const bool watchdogStop = err.contains("snapid run: safety stop: ") &&
                              (!err.contains(f.cause) || (f.namesSensor && !err.contains(sensor))) &&
                              err.contains(QRegularExpression("watchdogTimeout_ms|stream stalled|no robot state for|heartbeat"));
    const bool otherPhase = err.contains(f.cause) && (steps.isEmpty() || !steps.last().contains("] " + f.phase));
    return watchdogStop || otherPhase;
}

/// What is wrong with a finished run (empty: nothing), and its latency line. `retry`: the fault
/// was not tested (notTested) and the failure is not held against it yet.
QString judge(RunningFault& r, QString& figure, bool& retry) {
    const RunFault& f = *r.fault;
    const QString err = QString::fromUtf8(r.cli->readAllStandardError());
    const QString out = QString::fromUtf8(r.cli->readAllStandardOutput());
    const QString where = f.name + ": ";
    const QStringList steps = out.split('\n', Qt::SkipEmptyParts);
    retry = notTested(f, err, steps, sensorName(f.link, *r.emulator));
    if (r.cli->exitStatus() != QProcess::NormalExit || r.cli->exitCode() != 1) return where + "exit status is not 1: " + err;
    if (!err.contains("snapid run: safety stop: ") || !err.contains(f.cause)) return where + "not the cause: " + err;
    if (f.namesSensor && !err.contains(sensorName(f.link, *r.emulator))) return where + "the sensor is not named: " + err;
    if (steps.isEmpty() || !steps.last().contains("] " + f.phase)) return where + "not stopped during " + f.phase + ": " + out;
    // The emulator logs the stopl when its controller runs it, which can be a cycle after the
    // CLI has ended (the stop program outlives the connection, as on a real controller).
    std::optional<double> stop_ms;
    for (int i = 0; i < 100 && !(stop_ms = r.emulator->onsetToStop_ms("injected fault: ", f.onsetLine, f.stopLine)); ++i)
        QTest::qWait(20);
    if (!stop_ms) {
        retry = !r.emulator->logText().contains("injected fault: "); // stopped before the fault came
        return where + "no onset or stop in the emulator's log: " + r.emulator->logText().right(900);
    }
    figure = QString("%1: fault onset -> %2 %3 ms (bound %4 ms; %5)")
                 .arg(f.name, f.stopLine.trimmed())
                 .arg(*stop_ms, 0, 'f', 1)
                 .arg(f.bound_ms)
                 .arg(err.section("snapid run: ", 1).trimmed());
    return *stop_ms <= f.bound_ms ? QString() : where + "too late: " + figure;
}

} // namespace

Q_DECLARE_METATYPE(SensorLinkKind)

class TestEmulatedFaults : public QObject {
    Q_OBJECT
    QTemporaryDir _models;
    QString _model;
    QMap<QString, QString> _virtualCell; // kPlan's dataset on the virtual cell

private slots:
    void initTestCase() {
        const QString training = _models.filePath("training");
        _model = _models.filePath("model.json");
        QCOMPARE(run({"simulate", "-o", training, "--count", "131"}).exitCode, 0);
        QCOMPARE(run({"train", training, "-o", _model}).exitCode, 0);
        const QString virtualCell = _models.filePath("virtual");
        QCOMPARE(run(QStringList{"simulate", "-o", virtualCell} + kPlan).exitCode, 0);
        _virtualCell = trialsOf(virtualCell);
        QCOMPARE(_virtualCell.size(), 3);
    }

    // The issue's scenario and its siblings: every fault during the assembly motion and during
    // the probing, a few runs at a time, each against its own emulator.
    void aRunStopsOnEveryFaultWithinItsBound() {
        const QList<RunFault> faults = runFaults();
        std::list<const RunFault*> queue;
        for (const RunFault& f : faults) queue.push_back(&f);
        QSet<const RunFault*> rerun;
        std::list<RunningFault> running;
        QStringList failures, figures, untested;
        auto finish = [&](RunningFault& r) {
            QString figure;
            bool retry = false;
            const QString failure = judge(r, figure, retry);
            if (!failure.isEmpty() && retry && !rerun.contains(r.fault)) { // once: a second miss fails
                rerun.insert(r.fault);
                untested << failure.left(300);
                queue.push_back(r.fault);
                return;
            }
            if (!failure.isEmpty()) failures << failure;
            if (!figure.isEmpty()) figures << figure;
        };
        while (!queue.empty() || !running.empty()) {
            if (!queue.empty() && std::ssize(running) < kParallelRuns) {
                RunningFault& r = running.emplace_back();
                r.fault = queue.front();
                queue.pop_front();
                QVERIFY2(r.emulator->start(r.fault->faults, "1"), qPrintable(r.fault->name));
                r.cli->start(kSnapid, {"run", "--cell", writeCell(*r.dir, *r.emulator, kWatchdog_ms, r.fault->link),
                                       "--model", _model, "--offset", "1.5,-1.5"});
                r.cli->closeWriteChannel();
                r.started.start();
                continue;
            }
            QTest::qWait(20);
            for (auto it = running.begin(); it != running.end();) {
                if (it->cli->state() != QProcess::NotRunning) {
                    if (it->started.elapsed() > 120000) it->cli->kill(); // judged as a failure
                    ++it;
                    continue;
                }
                finish(*it);
                it = running.erase(it);
            }
        }
        for (const QString& f : figures) qInfo("%s", qPrintable(f));
        for (const QString& u : untested) qInfo("run again, the fault was not tested: %s", qPrintable(u));
        QVERIFY2(failures.isEmpty(), qPrintable(failures.join("\n")));
        QCOMPARE(figures.size(), faults.size());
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
        QTest::newRow("RTDE stall") << QStringList{"--stall-rtde-after", "4"} << urcap << "no robot state for";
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
        // The sound cell's watchdog at 500 ms: a loaded machine can hold a process for 100 ms, and
        // this step shows the resume, not a detection.
        const Result resumed = run({"collect", "--cell", writeCell(dir, sound, kResumeWatchdog_ms, link), "-o", emulated, "--resume"});
        QVERIFY2(resumed.exitCode == 0, qPrintable(resumed.err));
        QVERIFY2(resumed.out.contains(QString("(%1 already there, 3 in the plan").arg(kept)), qPrintable(resumed.out));
        QCOMPARE(trialsOf(emulated), _virtualCell);
    }
};

QTEST_GUILESS_MAIN(TestEmulatedFaults)
#include "tst_emulated_faults.moc"
