// SPDX-License-Identifier: Apache-2.0
// The Run workflow against the drivers' emulators: the Studio opens the emulated UR3 + FT300 from
// a cell description, runs an insertion as fixtured through the RTDE and URCap drivers, shows the
// decision and the plan, logs the run with the robot's name, and Simulate tries the plan on a
// virtual cell of its own (a real cell's path) and reports its verdict, the arm has not moved,
// and Execute stays available. A sensor stream that stalls mid-insertion stops the arm, and the
// status bar shows a line naming the sensor and the Acknowledge button (issue 14).
#include "EmulatedCellThread.h"
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "SafetyStopBar.h"
#include "StudioStatusBar.h"
#include "workflows/run/RunPanel.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "method/AllocatorTuning.h"
#include "project/Project.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <mutex>
#include <optional>

using snapid::studio::CellSession;
using snapid::studio::MainWindow;
using snapid::studio::run::RunPanel;
using snapid::studio::run::RunStatus;

namespace {
// The emulators' log lines with a monotonic stamp ("injected fault: ...", "stopl"), collected
// from their thread while the previous handler still prints everything.
std::mutex g_stampedMutex;
QStringList g_stamped;
QtMessageHandler g_previousHandler = nullptr;

void collectStamped(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (message.contains(QStringLiteral("(monotonic "))) {
        const std::lock_guard<std::mutex> lock(g_stampedMutex);
        g_stamped.append(message);
    }
    if (g_previousHandler) g_previousHandler(type, context, message);
}

std::optional<double> stampOf(const QString& line) {
    static const QRegularExpression stamp(QStringLiteral("\\(monotonic ([0-9.]+) s\\)"));
    const auto m = stamp.match(line);
    if (!m.hasMatch()) return std::nullopt;
    return QLocale::c().toDouble(m.captured(1));
}

// Milliseconds from the first line containing `onset` to the first later `stopl`.
std::optional<double> onsetToStopl_ms(const QString& onset) {
    const std::lock_guard<std::mutex> lock(g_stampedMutex);
    std::optional<double> start;
    for (const QString& line : g_stamped) {
        if (!start && line.contains(onset)) start = stampOf(line);
        else if (start && line.startsWith(QStringLiteral("stopl"))) {
            if (const auto stop = stampOf(line)) return (*stop - *start) * 1000.0;
        }
    }
    return std::nullopt;
}
} // namespace

class TestStudioEmulatedRun : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _folder;
    QString _project;

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_emulated_run"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_folder.isValid());
        _project = _folder.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(_project.toStdString(), "emulated run test");
    }

    void runAndSimulateOnTheEmulatedCell() {
        snapid::test::EmulatedCellThread emulator;
        QVERIFY2(emulator.error().isEmpty(), qPrintable(emulator.error()));
        const QString description = emulator.writeDescription(_folder.path());
        QVERIFY(!description.isEmpty());

        snapid::studio::StudioOptions options;
        options.cell = description;
        MainWindow window(options);
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_project));
        CellSession& cell = window.cellSession();
        QCOMPARE(cell.kind(), CellSession::Kind::Ur3);
        QTRY_VERIFY_WITH_TIMEOUT(!cell.isConnecting(), 10000);
        QVERIFY2(cell.lastError().isEmpty(), qPrintable(cell.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(cell.robotConnected() && cell.sensorConnected(), 5000);

        auto* action = window.findChild<QAction*>(QStringLiteral("runInsertionAction"));
        QVERIFY(action);
        action->trigger();
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("runPanel"));
        QVERIFY(dock && dock->isVisible());
        auto* panel = dock->findChild<RunPanel*>();
        QVERIFY(panel);

        // The insertion as fixtured, through the drivers. The emulator's part is centred, but the
        // panel still holds the virtual cell's last offset of (1.5, -1.5), as when the operator
        // forgets to say: the replica must not simulate the plan from an offset in another state.
        auto* dx = panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"));
        auto* dtheta = panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"));
        QVERIFY(dx && dtheta);
        dx->setValue(1.5);
        dtheta->setValue(-1.5);
        QSignalSpy identified(panel, &RunPanel::runIdentified);
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QTRY_VERIFY_WITH_TIMEOUT(run->isEnabled(), 5000);
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(identified.wait(30000));
        const auto* record = panel->currentRun();
        QVERIFY(record);
        QCOMPARE(record->status, RunStatus::Identified);
        QVERIFY2(record->cell.contains(QStringLiteral("127.0.0.1")), qPrintable(record->cell));
        const int state = record->insertion->decision.state;
        const QString banner = panel->findChild<QLabel*>(QStringLiteral("decisionBanner"))->text();
        QVERIFY2(banner.startsWith(QStringLiteral("State %1: ").arg(state)), qPrintable(banner));
        // A centred part as fixtured seats: the emulator's contact is the virtual cell's.
        QCOMPARE(state, 1);
        QVERIFY(panel->findChild<QListWidget*>(QStringLiteral("planList"))->count() >= 1);
        const QStringList logs = QDir(_project + QStringLiteral("/runs")).entryList({QStringLiteral("*.json")});
        QCOMPARE(logs.size(), 1);
        {
            // The log is written off the GUI thread: wait for the identified run's entry.
            nlohmann::json log;
            QVERIFY(QTest::qWaitFor([&] {
                std::ifstream in((_project + QStringLiteral("/runs/") + logs.front()).toStdString());
                log = nlohmann::json::parse(in, nullptr, false);
                return !log.is_discarded() && log.contains("decision");
            }, 5000));
            QCOMPARE(log.at("decision").at("state").get<int>(), state);
        }

        // Simulate on a virtual cell of its own: the real arm does not move.
        const auto before_mm = cell.takeSnapshot().tcp.position_mm;
        QSignalSpy ended(panel, &RunPanel::runEnded);
        auto* simulate = panel->findChild<QPushButton*>(QStringLiteral("simulateButton"));
        QTRY_VERIFY_WITH_TIMEOUT(simulate->isEnabled(), 5000);
        QTest::mouseClick(simulate, Qt::LeftButton);
        QVERIFY(ended.wait(30000));
        // The plan ran on the replica from the fixtured pose at the depth the real arm reached,
        // and the right plan (state 1: continue) seats the part there; the panel says so. The
        // cell has not moved, so the plan can still be executed there. (Issue 6: the replica once
        // started from the stale (1.5, -1.5) and a correct state-1 plan "would NOT seat"; now it
        // starts in the decided state's direction and logs why.)
        QVERIFY(panel->currentRun()->simulation);
        QVERIFY(!panel->currentRun()->simulatedOnSessionCell);
        const auto& entries = window.messageLog().entries();
        QVERIFY2(std::any_of(entries.begin(), entries.end(),
                             [](const auto& e) { return e.text.contains(QStringLiteral("is not in state 1's direction")); }),
                 "the replica's corrected start is logged");
        QCOMPARE(panel->currentRun()->status, RunStatus::Identified);
        const auto& simulation = *panel->currentRun()->simulation;
        QVERIFY(simulation.seated);
        QVERIFY(!simulation.steps.empty());
        QCOMPARE(simulation.steps.back().kind, snapid::cell::RecoveryStepKind::Outcome);
        const QString outcome = panel->findChild<QLabel*>(QStringLiteral("runOutcomeLabel"))->text();
        QVERIFY2(outcome.contains(QStringLiteral("would seat")), qPrintable(outcome));
        QVERIFY((cell.takeSnapshot().tcp.position_mm - before_mm).norm() < 0.5);
        QTRY_VERIFY(panel->findChild<QPushButton*>(QStringLiteral("executeButton"))->isEnabled());
    }

    void aSensorStallMidInsertionStopsTheArmAndNamesTheSensor() {
        snapid::test::EmulatedCellThread emulator;
        QVERIFY2(emulator.error().isEmpty(), qPrintable(emulator.error()));
        snapid::studio::StudioOptions options;
        options.cell = emulator.writeDescription(_folder.path());
        MainWindow window(options);
        window.setInteractive(false);
        window.show();
        QVERIFY(window.openProject(_project));
        CellSession& cell = window.cellSession();
        QTRY_VERIFY_WITH_TIMEOUT(!cell.isConnecting(), 10000);
        QVERIFY2(cell.lastError().isEmpty(), qPrintable(cell.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(cell.robotConnected() && cell.sensorConnected(), 5000);
        window.findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger();
        auto* panel = window.findChild<RunPanel*>();
        QVERIFY(panel);
        QSignalSpy jobs(&cell, &CellSession::jobFinished);
        QTRY_VERIFY_WITH_TIMEOUT(panel->runBlocker().isEmpty(), 5000);
        QVERIFY(panel->runInsertion());

        // Mid-insertion: at the start pose, then on the way down into the part.
        auto* steps = panel->findChild<QListWidget*>(QStringLiteral("runStepsList"));
        QTRY_VERIFY_WITH_TIMEOUT(!steps->findItems(QStringLiteral("start pose"), Qt::MatchContains).isEmpty(), 20000);
        const double startZ_mm = cell.takeSnapshot().tcp.position_mm.z();
        QTRY_VERIFY_WITH_TIMEOUT(cell.takeSnapshot().tcp.position_mm.z() > startZ_mm + 0.3, 10000);
        g_previousHandler = qInstallMessageHandler(collectStamped);
        emulator.setSensorStalled(true);

        // The arm stops and the run ends with the latched stop; the line names the sensor.
        QVERIFY(jobs.wait(20000));
        const QString error = jobs.front().at(2).toString();
        QVERIFY2(error.contains(QStringLiteral("safety stop")), qPrintable(error));
        QVERIFY(cell.needsUser());
        auto* bar = window.studioStatusBar()->safetyStopBar();
        QTRY_VERIFY(bar->isVisible());
        const QString line = bar->text();
        QVERIFY2(line.contains(cell.sensorName()) && line.contains(QStringLiteral("FT300 (URCap stream 127.0.0.1:")),
                 qPrintable(line));
        QVERIFY2(line.contains(QStringLiteral("sensor")), qPrintable(line));
        QCOMPARE(panel->currentRun()->status, RunStatus::Failed);

        // Onset to the controller's stopl on the emulator's clock: the description's watchdog
        // (250 ms) + one CB3 cycle to the stop command + one to run it, + 50 ms for a loaded machine.
        std::optional<double> latency_ms;
        QTRY_VERIFY_WITH_TIMEOUT((latency_ms = onsetToStopl_ms(QStringLiteral("URCap stream stalled"))).has_value(), 2000);
        qInstallMessageHandler(g_previousHandler);
        qInfo("sensor stall onset -> stopl: %.1f ms", *latency_ms);
        QVERIFY2(*latency_ms >= 0.0 && *latency_ms <= 250.0 + 2 * 8.0 + 50.0, qPrintable(QString::number(*latency_ms)));

        // The sensor back (the arm's pose comes with its samples): the arm is at rest, and the
        // user acknowledges with the button.
        emulator.setSensorStalled(false);
        QTest::qWait(500);
        const auto stopped_mm = cell.takeSnapshot().tcp.position_mm;
        QTest::qWait(300);
        QVERIFY((cell.takeSnapshot().tcp.position_mm - stopped_mm).norm() < 0.05);
        auto* acknowledge = bar->findChild<QPushButton*>(QStringLiteral("acknowledgeSafetyStopButton"));
        QTRY_VERIFY(acknowledge->isEnabled());
        QTest::mouseClick(acknowledge, Qt::LeftButton);
        QVERIFY(!cell.needsUser());
        QTRY_VERIFY(!bar->isVisible());
    }
};

QTEST_MAIN(TestStudioEmulatedRun)
#include "tst_studio_emulated_run.moc"
