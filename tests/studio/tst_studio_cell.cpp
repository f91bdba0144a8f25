// SPDX-License-Identifier: Apache-2.0
// The Studio on a described cell: the emulated UR3 and FT300 (in-process, on their own thread,
// loopback ports chosen by the system) opened from a cell description, as a user would with
// `snapid emulate ur3` and resources/cells/emulated.json.
#include "GuiTestBase.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "StudioStatusBar.h"
#include "ViewDock.h"

#include "EmulatedCellThread.h"

#if __has_include("ftplot/FtPlotWidget.h")
#include "ftplot/FtPlotWidget.h"
#define SNAPID_TEST_FTPLOT 1
#endif

#include <QAction>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QThread>
#include <QtTest>

#include <memory>

using snapid::studio::CellSession;
using snapid::studio::MainWindow;
using snapid::studio::TrialRunResult;
using snapid::test::EmulatedCellThread;

namespace {

bool logContains(const snapid::studio::MessageLog& log, const QString& text) {
    for (const auto& entry : log.entries())
        if (entry.text.contains(text)) return true;
    return false;
}

} // namespace

class TestStudioCell : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_cell"));
        QVERIFY(_folder.isValid());
    }

    void opensTheEmulatedCellAndRunsAndStopsTrials() {
        EmulatedCellThread emulator;
        QVERIFY2(emulator.error().isEmpty(), qPrintable(emulator.error()));
        const QString description = emulator.writeDescription(_folder.path());
        QVERIFY(!description.isEmpty());

        snapid::studio::MessageLog log;
        snapid::studio::StudioOptions options;
        options.cell = description; // as `snapid-studio --cell FILE`
        MainWindow window(options, &log);
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        CellSession& cell = window.cellSession();
        QCOMPARE(cell.kind(), CellSession::Kind::Ur3);

        // Connecting runs on the worker: the window is up and says so meanwhile.
        QTRY_VERIFY_WITH_TIMEOUT(!cell.isConnecting(), 10000);
        QVERIFY2(cell.lastError().isEmpty(), qPrintable(cell.lastError()));
        auto* bar = window.studioStatusBar();
        QTRY_VERIFY_WITH_TIMEOUT(bar->connectionText().contains(QStringLiteral("UR3 at 127.0.0.1 (SnapID emulator)")),
                                 3000);
        QTRY_VERIFY_WITH_TIMEOUT(bar->connectionText().contains(QStringLiteral("sensor connected")), 3000);
        QVERIFY2(bar->modeText().contains(QStringLiteral("RUNNING")), qPrintable(bar->modeText()));
        QVERIFY2(bar->modeText().contains(QStringLiteral("NORMAL")), qPrintable(bar->modeText()));
        QVERIFY2(bar->limitsText().contains(QStringLiteral("|F| 200 N")), qPrintable(bar->limitsText()));
        QVERIFY2(bar->rateText().contains(QStringLiteral(" Hz")), qPrintable(bar->rateText()));
        QVERIFY(logContains(log, QStringLiteral("connected: UR3")));

#ifdef SNAPID_TEST_FTPLOT
        // The sensor streams while the arm rests: its samples reach the plot without a trial.
        auto* plot = window.dock(QStringLiteral("ftPlot"))->findChild<snapid::widgets::FtPlotWidget*>();
        QVERIFY(plot);
        QTRY_VERIFY_WITH_TIMEOUT(plot->buffer().size() >= 10, 5000);
#endif

        // One trial to the end, its outcome in the log.
        QSignalSpy finished(&cell, &CellSession::trialFinished);
        QVERIFY(window.runOneTrial());
        QVERIFY(finished.wait(20000));
        auto result = finished.takeFirst().front().value<TrialRunResult>();
        QVERIFY2(result.end == TrialRunResult::End::Completed, qPrintable(result.message));
        QVERIFY(result.trial);
        QTRY_VERIFY(logContains(log, QStringLiteral("Trial %1: ").arg(result.id)));
#ifdef SNAPID_TEST_FTPLOT
        // The live plot marks where the trial's phases started (found in its buffer).
        QTRY_COMPARE_WITH_TIMEOUT(int(plot->phaseMarkers().size()), int(result.trial->trial.phases.size()), 3000);
        QCOMPARE(plot->phaseMarkers().front().phase, snapid::Phase::Assembly);
#endif

        // Stop during the next trial ends it as stopped, and the cell stays usable.
        QTRY_VERIFY(window.runTrialAction()->isEnabled());
        const auto before_mm = cell.takeSnapshot().tcp.position_mm;
        QVERIFY(window.runOneTrial());
        QTRY_VERIFY_WITH_TIMEOUT(window.studioStatusBar()->modeText().contains(QStringLiteral("moving")), 2000);
        // The robot reports the arm under way: Stop must end a motion, not only a queued call.
        QTRY_VERIFY_WITH_TIMEOUT((cell.takeSnapshot().tcp.position_mm - before_mm).norm() > 1.0, 5000);
        window.stopAction()->trigger();
        QVERIFY(finished.wait(10000));
        result = finished.takeFirst().front().value<TrialRunResult>();
        QCOMPARE(result.end, TrialRunResult::End::Stopped);
        // The Stop latched: acknowledged, the cell is usable again.
        QVERIFY(cell.needsUser());
        QTRY_VERIFY(!cell.isBusy());
        QVERIFY(window.acknowledgeSafetyStop());
        QVERIFY(!cell.needsUser());
        QTRY_VERIFY(window.runTrialAction()->isEnabled());
    }

    void anUnreachableCellIsOneLineInTheLogAndTheStatusBar() {
        QFile f(_folder.filePath(QStringLiteral("unreachable.json")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        // Port 9 (discard) on loopback: nothing listens there.
        f.write(R"({"format": "snapid-cell", "version": 1, "kind": "ur3", "name": "nowhere",
                    "robot": {"host": "127.0.0.1", "rtdePort": 9, "connectTimeout_ms": 500},
                    "sensor": {"link": "urcap", "port": 9}})");
        f.close();
        snapid::studio::MessageLog log;
        MainWindow window({}, &log);
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy failed(&window.cellSession(), &CellSession::cellFailed);
        QVERIFY(window.openCellDescription(f.fileName()));
        QVERIFY(window.cellSession().isConnecting());
        QVERIFY(failed.wait(15000));
        const QString error = failed.front().front().toString();
        QVERIFY2(error.contains(QStringLiteral("127.0.0.1:9")), qPrintable(error));
        QCOMPARE(window.studioStatusBar()->currentMessage(), error);
        QTRY_VERIFY(logContains(log, error));
        QVERIFY(!window.runOneTrial()); // nothing to run on
        // Back to the virtual cell.
        QVERIFY(window.openCellDescription(QStringLiteral("virtual")));
        QCOMPARE(window.cellSession().kind(), CellSession::Kind::Virtual);
        QVERIFY(window.studioStatusBar()->connectionText().startsWith(QStringLiteral("virtual cell")));
    }

private:
    QTemporaryDir _folder;
};

QTEST_MAIN(TestStudioCell)
#include "tst_studio_cell.moc"
