// SPDX-License-Identifier: Apache-2.0
// Kill anywhere, lose nothing (issue 17): `snapid simulate` and `snapid collect` on the emulated
// cell are killed with SIGKILL at seeded random moments and resumed each time; the final dataset
// must equal an uninterrupted run's, no trial lost or doubled, and after every kill the folder
// holds only whole trials equal to the uninterrupted run's. A moment is either a time after the
// start (inside the simulation or, on the emulated cell, inside or between a trial's motions and
// phases) or a step of an atomic save: just before the process's k-th fsync, syncfs or rename
// (KillAtCall.cpp, preloaded), i.e. with a temporary written but not flushed, flushed but not
// renamed, or renamed but its directory not flushed.
#include "EmulatedCellProcess.h"

#include "method/Dataset.h"
#include "method/Error.h"

#include <QElapsedTimer>
#include <QtTest>

#include <csignal>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>

using namespace snapid::tests;
namespace fs = std::filesystem;

namespace {

constexpr int kKillsOfSimulate = 20;
constexpr int kKillsOfCollect = 6;
// The sensor and heartbeat watchdogs get 1 s: three processes share a loaded machine here, and
// the watchdogs are tested elsewhere (tst_cell_safety_faults, the driver suites, tst_emulated_cell).
constexpr int kWatchdog_ms = 1000;
const QStringList kSimulatePlan = {"--plan", "random", "--count", "12", "--seed", "9"};
const QStringList kCollectPlan = {"--plan", "random", "--count", "3", "--seed", "5"};
const char* const kOperations[] = {"fsync", "syncfs", "rename"};

struct Moment {
    QString killAt;   ///< "rename:3" (a save step), or empty: kill after `delay_ms`
    int delay_ms = 0;
    QString text() const { return killAt.isEmpty() ? QString("after %1 ms").arg(delay_ms) : "before " + killAt; }
};

struct Outcome {
    bool killed = false;
    int exitCode = -1;
    QString err;
};

// Starts `snapid ARGS` with the kill library preloaded; kills it at `moment`.
Outcome runUntil(const QStringList& args, const Moment& moment, const QString& countsFile = {}) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("LD_PRELOAD", SNAPID_KILL_AT_CALL);
    if (!moment.killAt.isEmpty()) env.insert("SNAPID_KILL_AT", moment.killAt);
    if (!countsFile.isEmpty()) env.insert("SNAPID_KILL_COUNTS", countsFile);
    p.setProcessEnvironment(env);
    p.start(kSnapid, args);
    p.closeWriteChannel();
    if (moment.killAt.isEmpty() && moment.delay_ms > 0 && !p.waitForFinished(moment.delay_ms))
        ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
    if (!p.waitForFinished(180000)) p.kill();
    p.waitForFinished();
    Outcome o;
    o.killed = p.exitStatus() == QProcess::CrashExit;
    o.exitCode = o.killed ? -1 : p.exitCode();
    o.err = QString::fromUtf8(p.readAllStandardError());
    return o;
}

std::map<QString, long> readCounts(const QString& file) {
    std::map<QString, long> counts;
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return counts;
    for (const QByteArray& line : f.readAll().split('\n')) {
        const auto parts = line.split(' ');
        if (parts.size() == 2) counts[QString::fromUtf8(parts[0])] = parts[1].toLong();
    }
    return counts;
}

Moment drawMoment(std::mt19937_64& random, const std::map<QString, long>& counts, int duration_ms) {
    Moment m;
    const auto kind = random() % 4;
    if (kind == 3) {
        m.delay_ms = 1 + static_cast<int>(random() % static_cast<unsigned>(duration_ms));
    } else {
        const long total = std::max(1L, counts.at(kOperations[kind]));
        m.killAt = QString("%1:%2").arg(kOperations[kind]).arg(1 + static_cast<long>(random() % total));
    }
    return m;
}

bool sameTrial(const snapid::Trial& a, const snapid::Trial& b) {
    if (a.id != b.id || a.state != b.state || a.outcome != b.outcome || a.phases.size() != b.phases.size()) return false;
    if (a.offset.has_value() != b.offset.has_value() ||
        (a.offset && (a.offset->dx_mm != b.offset->dx_mm || a.offset->dtheta_z_deg != b.offset->dtheta_z_deg)))
        return false;
    for (const auto& [phase, profile] : a.phases)
        if (!b.phases.count(phase) || snapid::phaseCsvText(profile) != snapid::phaseCsvText(b.phases.at(phase))) return false;
    return true;
}

// After a kill: the folder reads (if it has a dataset yet) and holds only whole trials of the
// reference, each once. Returns an empty string or what is wrong.
QString checkPartial(const fs::path& folder, const std::map<std::string, snapid::Trial>& reference, bool sameData) {
    if (!fs::exists(folder / "dataset.json")) return {};
    snapid::Dataset d;
    try {
        d = snapid::loadDataset(folder);
    } catch (const snapid::DataError& e) {
        return QString("the dataset does not load: ") + e.what();
    }
    std::set<std::string> seen;
    for (const snapid::Trial& t : d.trials) {
        if (!seen.insert(t.id).second) return QString::fromStdString("trial " + t.id + " twice");
        const auto it = reference.find(t.id);
        if (it == reference.end()) return QString::fromStdString("trial " + t.id + " is not in the plan");
        if (sameData ? !sameTrial(t, it->second) : (t.state != it->second.state || t.outcome != it->second.outcome))
            return QString::fromStdString("trial " + t.id + " differs from the uninterrupted run's");
    }
    return {};
}

std::map<std::string, snapid::Trial> trialsById(const snapid::Dataset& d) {
    std::map<std::string, snapid::Trial> out;
    for (const snapid::Trial& t : d.trials) out[t.id] = t;
    return out;
}

} // namespace

class TestKillAnywhere : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;

    // Kills `command` (simulate or collect into `folder`) at `kills` moments, resuming after each,
    // and finishes the campaign. A run that completes before its moment starts a new campaign in a
    // fresh folder (checked like the last one), so every moment counts a real kill.
    void killAndResume(const QStringList& start, const QStringList& resume, const fs::path& folder, int kills,
                       std::uint64_t seed, const snapid::Dataset& reference, bool sameData,
                       const std::map<QString, long>& counts, int duration_ms,
                       const std::function<void()>& afterKill = {}) {
        const auto expected = trialsById(reference);
        std::mt19937_64 random(seed);
        auto checkComplete = [&] {
            const snapid::Dataset d = snapid::loadDataset(folder);
            QCOMPARE(d.trials.size(), reference.trials.size());
            QVERIFY2(checkPartial(folder, expected, sameData).isEmpty(), qPrintable(checkPartial(folder, expected, sameData)));
            if (sameData) QCOMPARE(snapid::datasetDigest(d), snapid::datasetDigest(reference));
        };
        int killed = 0;
        while (killed < kills) {
            const Moment moment = drawMoment(random, counts, duration_ms);
            const bool resuming = fs::exists(folder / "campaign.json");
            const Outcome o = runUntil(resuming ? resume : start, moment);
            if (o.killed) {
                ++killed;
                qInfo("kill %d: %s %s", killed, resuming ? "resume" : "start", qPrintable(moment.text()));
                const QString problem = checkPartial(folder, expected, sameData);
                QVERIFY2(problem.isEmpty(), qPrintable(QString("killed %1: %2").arg(moment.text(), problem)));
                if (afterKill) afterKill();
                if (QTest::currentTestFailed()) return;
                continue;
            }
            QVERIFY2(o.exitCode == 0, qPrintable(QString("%1 (%2): exit %3: %4")
                                                      .arg(resuming ? "resume" : "start", moment.text())
                                                      .arg(o.exitCode)
                                                      .arg(o.err)));
            checkComplete();
            if (QTest::currentTestFailed()) return;
            fs::remove_all(folder); // the moment came after the end: the next kills go into a new campaign
        }
        const Outcome o = runUntil(fs::exists(folder / "campaign.json") ? resume : start, {});
        QVERIFY2(o.exitCode == 0, qPrintable(o.err));
        checkComplete();
    }

private slots:
    void initTestCase() { QVERIFY(_dir.isValid()); }

    void simulateKilledAnywhereLosesNothing() {
        const QString reference = _dir.filePath("reference");
        const QString counts = _dir.filePath("counts.txt");
        QElapsedTimer clock;
        clock.start();
        const Outcome r = runUntil(QStringList{"simulate", "-o", reference} + kSimulatePlan, {}, counts);
        const int duration_ms = static_cast<int>(clock.elapsed());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const auto calls = readCounts(counts);
        QVERIFY2(calls.at("rename") > 12 && calls.at("fsync") > 12, "each trial's commit renames and flushes");
        const fs::path folder = _dir.filePath("killed").toStdString();
        killAndResume(QStringList{"simulate", "-o", QString::fromStdString(folder.string())} + kSimulatePlan,
                      {"simulate", "-o", QString::fromStdString(folder.string()), "--resume"}, folder, kKillsOfSimulate,
                      20261224, snapid::loadDataset(reference.toStdString()), true, calls, duration_ms);
        if (QTest::currentTestFailed()) return;
    }

    void collectOnTheEmulatedCellKilledAnywhereLosesNothing() {
        auto emulator = std::make_unique<Emulator>();
        QVERIFY(emulator->start());
        // A kill inside the fixture leaves the arm below the start height; the next run's part
        // supply lifts it (the emulator's reset pose), and a probing ended off its centre leaves
        // the fixture straight up first (docs/safety.md): no run may be refused.
        QTemporaryDir dir;
        const QString cell = writeCell(dir, *emulator, kWatchdog_ms);
        const QString virtualCell = dir.filePath("virtual");
        QCOMPARE(run(QStringList{"simulate", "-o", virtualCell} + kCollectPlan).exitCode, 0);

        const QString reference = dir.filePath("reference");
        const QString counts = dir.filePath("counts.txt");
        QElapsedTimer clock;
        clock.start();
        const Outcome r = runUntil(QStringList{"collect", "--cell", cell, "-o", reference} + kCollectPlan, {}, counts);
        const int duration_ms = static_cast<int>(clock.elapsed());
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(trialsOf(reference), trialsOf(virtualCell)); // the emulated cell decides as the virtual one

        const fs::path folder = dir.filePath("killed").toStdString();
        const QString out = QString::fromStdString(folder.string());
        killAndResume(QStringList{"collect", "--cell", cell, "-o", out} + kCollectPlan,
                      {"collect", "--cell", cell, "-o", out, "--resume"}, folder, kKillsOfCollect, 5,
                      snapid::loadDataset(virtualCell.toStdString()), false, readCounts(counts), duration_ms,
                      [&] {
                          // Nobody sends heartbeats: the watchdog ends the streamed motion first.
                          QTRY_COMPARE_WITH_TIMEOUT(emulator->dashboard("running"), QString("Program running: false"), 5000);
                      });
        if (QTest::currentTestFailed()) return;
        QCOMPARE(trialsOf(out), trialsOf(virtualCell));
    }
};

QTEST_GUILESS_MAIN(TestKillAnywhere)
#include "tst_kill_anywhere.moc"
