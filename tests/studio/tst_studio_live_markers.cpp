// SPDX-License-Identifier: Apache-2.0
// The live F/T plot's phase and t_span markers (issue 16: once seen drawn 2-4 times over each
// other): after consecutive live trials, a campaign's trials, a project reopened, a model deployed
// during a trial or a Run dock insertion, a language change during a trial, and Simulate after an
// insertion, each phase a trial began is marked exactly once; they stay while an operator looks
// (a few seconds), also for a job that began and ended between two of the window's snapshots.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "ViewDock.h"
#include "ftplot/FtPlotWidget.h"
#include "workflows/run/RunPanel.h"


#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QEvent>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <map>

using snapid::studio::MainWindow;
using snapid::widgets::FtPlotWidget;
using State = snapid::studio::CollectionRunPage::State;

namespace {

FtPlotWidget* ftPlot(const MainWindow& window) {
    snapid::studio::ViewDock* dock = window.dock(QStringLiteral("ftPlot"));
    return dock ? dock->findChild<FtPlotWidget*>() : nullptr;
}

/// Empty when no two markers of one phase are closer than a trial's phase takes (drawn over each
/// other) and there is one t_span line per assembly start, else what is wrong.
QString stackedMarkers(const FtPlotWidget& plot) {
    std::map<snapid::Phase, std::vector<double>> starts;
    for (const auto& m : plot.phaseMarkers()) starts[m.phase].push_back(m.t_s);
    for (auto& [phase, times] : starts) {
        std::sort(times.begin(), times.end());
        for (std::size_t i = 1; i < times.size(); ++i)
            if (times[i] - times[i - 1] < 1.0)
                return QStringLiteral("phase %1 marked twice %2 s apart (at %3 s)")
                    .arg(int(phase)).arg(times[i] - times[i - 1]).arg(times[i]);
    }
    int tSpans = 0;
    for (const auto& line : plot.markerLines()) tSpans += line.tSpan ? 1 : 0;
    const int assemblies = starts.count(snapid::Phase::Assembly) ? int(starts.at(snapid::Phase::Assembly).size()) : 0;
    if (plot.tSpan() > 0 && tSpans != assemblies) return QStringLiteral("%1 t_span lines for %2 assembly starts").arg(tSpans).arg(assemblies);
    return {};
}

/// Empty when the plot marks each phase of `expected` as many times as it says, none stacked.
QString markerProblem(const FtPlotWidget& plot, const std::map<snapid::Phase, int>& expected) {
    std::map<snapid::Phase, int> count;
    for (const auto& m : plot.phaseMarkers()) ++count[m.phase];
    if (count != expected) {
        const auto text = [](const std::map<snapid::Phase, int>& counts) {
            QStringList parts;
            for (const auto& [phase, n] : counts) parts << QStringLiteral("%1 x %2").arg(n).arg(int(phase));
            return parts.join(QStringLiteral(", "));
        };
        return QStringLiteral("markers of phases %1, expected %2").arg(text(count), text(expected));
    }
    return stackedMarkers(plot);
}

/// Runs the window's one live trial (Cell ▸ Run One Trial) to its end, `during` called while it runs.
/// How long an operator looks at the plot after a trial before going on.
constexpr int kOperatorLook_ms = 3000;

bool runLiveTrial(MainWindow& window, const std::function<void()>& during = {}) {
    if (!window.runOneTrial()) return false;
    // The assembly has begun (it is marked) before `during` runs: the trial is under way.
    if (!QTest::qWaitFor([&] { return !ftPlot(window)->phaseMarkers().isEmpty(); }, 15000)) return false;
    if (during) during();
    if (!QTest::qWaitFor([&] { return !window.cellSession().isBusy(); }, 30000)) return false;
    QTest::qWait(300); // the snapshot after the trial
    return true;
}

} // namespace

class TestStudioLiveMarkers : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _dir;

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_live_markers"));
        QVERIFY(_dir.isValid());
    }

    void liveTrialsReopenDeployAndLanguageChangeMarkEachPhaseOnce() {
        const QString folder = _dir.filePath(QStringLiteral("trained"));
        snapid::test::createTrainedGridProject(folder.toStdString(), "trained");
        MainWindow window; // the virtual cell paced to the wall clock, as a user sees it
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(folder));
        FtPlotWidget* plot = ftPlot(window);
        QVERIFY(plot);
        QVERIFY(plot->tSpan() > 0);
        // One trial: the phases it recorded are the set every later trial must show once.
        QVERIFY(runLiveTrial(window));
        std::map<snapid::Phase, int> once;
        for (const auto& m : plot->phaseMarkers()) once[m.phase] = 1;
        QVERIFY(once.count(snapid::Phase::Assembly));
        QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(markerProblem(*plot, once)));
        // Consecutive trials.
        for (int k = 0; k < 2; ++k) {
            QVERIFY(runLiveTrial(window));
            QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(QStringLiteral("trial %1: ").arg(k + 2) + markerProblem(*plot, once)));
        }
        // The project reopened (its documents pushed to every view again), then a trial.
        QVERIFY(window.openProject(folder));
        QVERIFY(runLiveTrial(window));
        QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(QStringLiteral("after a reopen: ") + markerProblem(*plot, once)));
        // A model deployed during a trial (Retrain & Deploy ends with reloadModel).
        QVERIFY(runLiveTrial(window, [&] { QVERIFY(window.reloadModel()); }));
        QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(QStringLiteral("a deploy during a trial: ") + markerProblem(*plot, once)));
        // A language change during a trial: every widget retranslates.
        QVERIFY(runLiveTrial(window, [] {
            for (QWidget* w : QApplication::allWidgets()) {
                QEvent change(QEvent::LanguageChange);
                QCoreApplication::sendEvent(w, &change);
            }
        }));
        QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(QStringLiteral("a language change: ") + markerProblem(*plot, once)));
    }

    /// The Run dock: an insertion with a model deployed while it runs, then Simulate (its attempts
    /// follow the insertion on the plot without a clear): each phase start marked once.
    void runInsertionWithADeployDuringItMarksEachPhaseOnce() {
        const QString folder = _dir.filePath(QStringLiteral("run"));
        snapid::test::createTrainedGridProject(folder.toStdString(), "run");
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(folder));
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        FtPlotWidget* plot = ftPlot(window);
        QVERIFY(plot);
        auto* action = window.findChild<QAction*>(QStringLiteral("runInsertionAction"));
        QVERIFY(action);
        action->trigger();
        auto* panel = window.findChild<snapid::studio::run::RunPanel*>();
        QVERIFY(panel);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"))->setValue(1.5);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"))->setValue(-1.5);
        QSignalSpy identified(panel, &snapid::studio::run::RunPanel::runIdentified);
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QTRY_VERIFY(run->isEnabled());
        QTest::mouseClick(run, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!plot->phaseMarkers().isEmpty(), 15000);
        QVERIFY(window.reloadModel()); // deployed while the insertion runs
        QVERIFY(identified.wait(20000));
        QTest::qWait(300);
        std::map<snapid::Phase, int> once;
        for (const auto& m : plot->phaseMarkers()) once[m.phase] = 1;
        QVERIFY2(markerProblem(*plot, once).isEmpty(), qPrintable(QStringLiteral("the insertion: ") + markerProblem(*plot, once)));
        QSignalSpy ended(panel, &snapid::studio::run::RunPanel::runEnded);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("simulateButton")), Qt::LeftButton);
        QVERIFY(ended.wait(30000));
        QTest::qWait(300);
        QVERIFY(plot->phaseMarkers().size() > int(once.size())); // the attempts were marked too
        QVERIFY2(stackedMarkers(*plot).isEmpty(), qPrintable(QStringLiteral("Simulate: ") + stackedMarkers(*plot)));
    }

    /// A campaign's trials follow each other without the plot being cleared: each is marked once,
    /// at its own time (the virtual cell's clock restarts at every part).
    void campaignTrialsAreEachMarkedOnceAtTheirOwnTime() {
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("campaign"));
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        FtPlotWidget* plot = ftPlot(*window);
        QVERIFY(plot);
        auto* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        snapid::test::setLinePlan(*wizard, "line", 1.0); // three trials, no probing
        auto* run = snapid::test::passCellCheck(*wizard);
        QVERIFY(run);
        for (int k = 1; k <= 3; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            // An operator looks at the plot for a few seconds before confirming: every trial's
            // marker is there all that time (the fast virtual cell's trial may have begun and
            // ended between two snapshots).
            QTest::qWait(kOperatorLook_ms);
            const std::map<snapid::Phase, int> expected{{snapid::Phase::Assembly, k}};
            QVERIFY2(markerProblem(*plot, expected).isEmpty(),
                     qPrintable(QStringLiteral("trial %1: ").arg(k) + markerProblem(*plot, expected)));
            snapid::test::click(snapid::test::child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
    }

    /// A job (as a campaign's trial) that begins and ends between two ticks of the window's
    /// snapshot timer, here while the GUI thread is busy: its samples and phase start still reach
    /// the plot, and stay there.
    void aJobBetweenTwoSnapshotsStillReachesThePlot() {
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("short-job"));
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        FtPlotWidget* plot = ftPlot(*window);
        QVERIFY(plot);
        QTest::qWait(300); // the snapshots after opening the cell have gone out
        const std::size_t before = plot->buffer().size();
        snapid::studio::CellSession& cell = window->cellSession();
        QSignalSpy finished(&cell, &snapid::studio::CellSession::jobFinished);
        QVERIFY(cell.runJob(QStringLiteral("short"), [](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
            devices.arm.hold(0.2);
            devices.phaseStarted(snapid::Phase::Assembly, devices.sensor.lastSample().t_s);
            devices.arm.hold(0.2);
        }));
        // The GUI thread handles no timer until the job has ended: no tick sees the cell busy.
        QElapsedTimer waited;
        waited.start();
        while (finished.isEmpty() && waited.elapsed() < 10000) {
            QCoreApplication::sendPostedEvents(); // the job's end, never a timer
            QThread::msleep(1);
        }
        QCOMPARE(finished.size(), 1);
        QVERIFY(!cell.isBusy());
        QTest::qWait(kOperatorLook_ms);
        QVERIFY2(plot->buffer().size() > before, "the job's samples never reached the plot");
        const std::map<snapid::Phase, int> expected{{snapid::Phase::Assembly, 1}};
        QVERIFY2(markerProblem(*plot, expected).isEmpty(), qPrintable(markerProblem(*plot, expected)));
    }
};

QTEST_MAIN(TestStudioLiveMarkers)
#include "tst_studio_live_markers.moc"
