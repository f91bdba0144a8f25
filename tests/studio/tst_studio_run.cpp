// SPDX-License-Identifier: Apache-2.0
// The Run workflow driven by clicks on the virtual cell: an insertion at (1.5 mm, -1.5 deg) with a
// model trained here shows state 7 in the banner, the plan steps and its path; Simulate seats the
// part; the run is logged and added to the dataset; Execute asks for confirmation with the plan and
// the limits, and Stop during its motion halts the arm and logs the run as stopped; the project's
// earlier runs are listed from their logs (newest first, a broken log named in the message log) and
// selecting one shows its decision and plan again.
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "ViewDock.h"
#include "ftplot/FtPlotWidget.h"
#include "workflows/run/RunPanel.h"
#include "workflows/collection/StartPoseShift.h"
#include "workflows/run/RunRecord.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "cell/VirtualCell.h"
#include "method/AllocatorTuning.h"
#include "project/Project.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using snapid::studio::MainWindow;
using snapid::studio::run::RunPanel;
using snapid::studio::run::RunStatus;

namespace {

nlohmann::json readJson(const QString& file) {
    std::ifstream in(file.toStdString());
    return nlohmann::json::parse(in);
}

/// SNAPID_SCREENSHOT_DIR set: the window as it is, for the user guide.
void screenshot(QWidget& window, const char* name) {
    const QString dir = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    QTest::qWait(300); // let the views repaint
    window.grab().save(dir + QLatin1Char('/') + QLatin1String(name));
}

/// The run's log once it holds `status` (the panel writes its logs off the GUI thread).
nlohmann::json logWithStatus(const QString& file, const std::string& status) {
    nlohmann::json log;
    (void)QTest::qWaitFor([&] { // a timeout returns the log as it is: the caller's checks say what is wrong
        std::ifstream in(file.toStdString());
        log = nlohmann::json::parse(in, nullptr, false);
        return !log.is_discarded() && log.value("status", std::string()) == status;
    }, 5000);
    return log;
}

QString onlyRunLog(const QString& projectFolder, const QString& runId) {
    const QStringList files = QDir(projectFolder + QStringLiteral("/runs")).entryList({QStringLiteral("*-%1.json").arg(runId)});
    return files.size() == 1 ? projectFolder + QStringLiteral("/runs/") + files.front() : QString();
}

Eigen::Vector3d tcpOf(MainWindow& window) {
    return window.cellSession().virtualCell().inspect(
        [](const snapid::cell::VirtualCellWorld& w) { return Eigen::Vector3d(w.tcpPose().position_mm); });
}

} // namespace

class TestStudioRun : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _folder;
    QString _project;

    /// The dock's panel after Cell ▸ Run Insertion…, offset and seed set.
    RunPanel* openRunPanel(MainWindow& window, double dx, double dth, int seed) {
        auto* action = window.findChild<QAction*>(QStringLiteral("runInsertionAction"));
        if (!action) return nullptr;
        action->trigger();
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("runPanel"));
        if (!dock || !dock->isVisible()) return nullptr;
        auto* panel = dock->findChild<RunPanel*>();
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"))->setValue(dx);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"))->setValue(dth);
        panel->findChild<QSpinBox*>(QStringLiteral("runSeedSpin"))->setValue(seed);
        return panel;
    }

    bool runAndIdentify(RunPanel* panel) {
        QSignalSpy identified(panel, &RunPanel::runIdentified);
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        if (!QTest::qWaitFor([run] { return run->isEnabled(); }, 5000)) return false;
        QTest::mouseClick(run, Qt::LeftButton);
        return identified.wait(20000);
    }

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_run"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_folder.isValid());
        _project = _folder.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(_project.toStdString(), "run test");
    }

    void withoutAModelTheRunButtonSaysWhy() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(panel);
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QTRY_VERIFY(!run->isEnabled());
        QVERIFY2(run->toolTip().contains(QStringLiteral("project")), qPrintable(run->toolTip()));
    }

    void runShowsState7AndThePlanAndSimulateSeats() {
        MainWindow window;
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_project));
        QVERIFY(window.model());
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(panel);
        QVERIFY(runAndIdentify(panel));
        screenshot(window, "studio-run-decision.png");

        // The Run dock's insertion reports its phases to the live plot as the Cell menu's trial does.
        auto* plot = window.dock(QStringLiteral("ftPlot"))->findChild<snapid::widgets::FtPlotWidget*>();
        QVERIFY(plot);
        QTRY_VERIFY(!plot->phaseMarkers().isEmpty());
        QCOMPARE(plot->phaseMarkers().front().phase, snapid::Phase::Assembly);

        // The decision: banner, plan steps, and the run's log.
        const QString banner = panel->findChild<QLabel*>(QStringLiteral("decisionBanner"))->text();
        QVERIFY2(banner.startsWith(QStringLiteral("State 7: dx > 0, dθz < 0 — p ")), qPrintable(banner));
        const auto* run = panel->currentRun();
        QCOMPARE(run->status, RunStatus::Identified);
        QVERIFY(run->insertion->decision.probed == banner.contains(QStringLiteral("from probing")));
        auto* plan = panel->findChild<QListWidget*>(QStringLiteral("planList"));
        QCOMPARE(plan->count(), 3);
        QVERIFY(plan->item(0)->text().contains(QStringLiteral("back off")));
        QVERIFY(plan->item(1)->text().contains(QStringLiteral("-1.00 mm in x, +1.00° about z")));
        QVERIFY(plan->item(2)->text().contains(QStringLiteral("insert again")));
        QString file;
        QTRY_VERIFY(!(file = onlyRunLog(_project, run->id)).isEmpty());
        QCOMPARE(logWithStatus(file, "identified").at("decision").at("state").get<int>(), 7);

        // Simulate: on the session's virtual cell, to the seated part.
        QSignalSpy ended(panel, &RunPanel::runEnded);
        auto* simulate = panel->findChild<QPushButton*>(QStringLiteral("simulateButton"));
        QVERIFY(simulate->isEnabled());
        QTest::mouseClick(simulate, Qt::LeftButton);
        QVERIFY(ended.wait(20000));
        QCOMPARE(panel->currentRun()->status, RunStatus::Simulated);
        QVERIFY(panel->currentRun()->simulation->seated);
        QVERIFY(panel->findChild<QLabel*>(QStringLiteral("runOutcomeLabel"))->text().contains(QStringLiteral("seated")));
        screenshot(window, "studio-run-simulated.png");
        const auto log = logWithStatus(file, "simulated");
        QCOMPARE(log.at("outcome").get<std::string>(), std::string("seated"));
        QCOMPARE(log.at("plan").at("steps").size(), std::size_t(3));
        QVERIFY(log.at("phases").contains("assembly"));
        QVERIFY(!panel->findChild<QPushButton*>(QStringLiteral("executeButton"))->isEnabled());

        // Add to dataset: a trial labelled 7 by the offset's sign rule, the window's dataset reloaded.
        const std::size_t before = window.dataset()->trials.size();
        auto* add = panel->findChild<QPushButton*>(QStringLiteral("addToDatasetButton"));
        QTRY_VERIFY(add->isEnabled());
        QTest::mouseClick(add, Qt::LeftButton);
        QTRY_COMPARE(window.dataset()->trials.size(), before + 1);
        const snapid::Trial* added = window.dataset()->findTrial("run_" + panel->currentRun()->id.toStdString());
        QVERIFY(added);
        QCOMPARE(*added->state, 7);
        QVERIFY(added->hasPhase(snapid::Phase::Assembly));
        QVERIFY(!add->isEnabled());
        QTRY_VERIFY(readJson(file).value("dataset_trial", std::string()) == added->id);
    }

    void executeAsksFirstAndStopHaltsTheArm() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_project));
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(runAndIdentify(panel));
        QCOMPARE(panel->currentRun()->insertion->decision.state, 7);
        // A new run id: the first test's run is logged in the same project.
        QCOMPARE(panel->currentRun()->id, QStringLiteral("r0002"));

        // Cancel in the confirmation: nothing moves.
        auto* execute = panel->findChild<QPushButton*>(QStringLiteral("executeButton"));
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Cancel);
        const auto before = tcpOf(window);
        QTest::mouseClick(execute, Qt::LeftButton);
        QCOMPARE(dialogs().seen().size(), 1);
        QCOMPARE(dialogs().seen().front().title, QStringLiteral("Execute the recovery plan"));
        QVERIFY(dialogs().seen().front().text.contains(QStringLiteral("back off")));
        // The limits the plan's steps keep, by name; the abort's back-off is not the plan's.
        QVERIFY(dialogs().seen().front().text.contains(QStringLiteral("Abort force |F|: 200 N (abortForce_N)")));
        QVERIFY(dialogs().seen().front().text.contains(QStringLiteral("Back-off after an abort: 2 mm")));
        QVERIFY(!dialogs().seen().front().text.contains(QStringLiteral("backOff_mm =")));
        QVERIFY(!dialogs().seen().front().text.contains(QStringLiteral("Sensor watchdog")));
        QVERIFY(!window.cellSession().isBusy());
        QVERIFY((tcpOf(window) - before).norm() < 1e-9);

        // Yes: the plan runs paced (real time), and Stop (the window's action, Esc) halts the arm.
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 1.0);
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        QSignalSpy ended(panel, &RunPanel::runEnded);
        QTest::mouseClick(execute, Qt::LeftButton);
        QCOMPARE(dialogs().seen().size(), 1);
        QVERIFY(window.cellSession().isBusy());
        QTRY_VERIFY_WITH_TIMEOUT((tcpOf(window) - before).norm() > 0.3, 5000);
        window.stopAction()->trigger();
        QVERIFY(ended.wait(10000));
        const auto* run = panel->currentRun();
        QCOMPARE(run->status, RunStatus::Stopped);
        QVERIFY(run->execution);
        QCOMPARE(run->execution->end, snapid::cell::PlanExecution::End::Stopped);
        QCOMPARE(*run->execution->steps.back().moveEnd, snapid::cell::MoveEnd::Stopped);
        QTRY_VERIFY(!window.cellSession().isBusy());
        const auto rest = tcpOf(window);
        QTest::qWait(200);
        QVERIFY((tcpOf(window) - rest).norm() < 1e-9);
        QVERIFY(!window.cellSession().virtualCell().partSeated());
        const auto log = logWithStatus(onlyRunLog(_project, run->id), "stopped");
        QCOMPARE(log.at("status").get<std::string>(), std::string("stopped"));
        QCOMPARE(log.at("execution").at("steps").back().at("move_end").get<std::string>(), std::string("stopped"));
        // A stopped run is not a labelled trial.
        QVERIFY(!panel->findChild<QPushButton*>(QStringLiteral("addToDatasetButton"))->isEnabled());
        // This session's run first, then the first test's run (an earlier session's, from its log).
        auto* runs = panel->findChild<QListWidget*>(QStringLiteral("runsList"));
        QTRY_COMPARE(runs->count(), 2);
        QVERIFY(runs->item(0)->text().startsWith(QStringLiteral("r0002")));
        QVERIFY(runs->item(1)->text().startsWith(QStringLiteral("r0001")));
    }

    void earlierRunsAreListedFromTheProjectsLogs() {
        // A project with two run logs of earlier sessions and one broken file.
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("earlier"));
        snapid::project::Project::create(folder.toStdString(), "earlier runs");
        const std::filesystem::path projectFolder = folder.toStdString();
        snapid::studio::run::RunRecord simulated;
        simulated.id = QStringLiteral("r0001");
        simulated.started = QStringLiteral("2026-03-01T10:00:00Z");
        simulated.cell = QStringLiteral("virtual");
        simulated.modelVersion = QStringLiteral("v0001");
        simulated.offset = {.dx_mm = 1.5, .dtheta_z_deg = -1.5};
        simulated.status = RunStatus::Simulated;
        snapid::cell::IdentifiedInsertion insertion;
        insertion.decision.state = 7;
        insertion.decision.assemblyState = 7;
        insertion.decision.assembly.state = 7;
        for (double p : {0.9, 0.8}) {
            snapid::NodeVisit visit;
            visit.probability = p;
            insertion.decision.assembly.visits.push_back(visit);
        }
        insertion.decision.probability = 0.9 * 0.8; // what decide() gives for an uncalibrated tree
        simulated.insertion = insertion;
        simulated.plan = snapid::planRecovery(7, 3.0, snapid::cell::RecoveryRunSettings{}.recovery);
        snapid::cell::RecoveryRun done;
        done.seated = true;
        simulated.simulation = done;
        snapid::studio::run::writeRunLog(projectFolder, simulated);
        snapid::studio::run::RunRecord stopped;
        stopped.id = QStringLiteral("r0002");
        stopped.started = QStringLiteral("2026-03-02T09:30:00Z");
        stopped.status = RunStatus::Stopped;
        stopped.message = QStringLiteral("stopped by the user");
        snapid::studio::run::writeRunLog(projectFolder, stopped);
        {
            std::ofstream broken(projectFolder / "runs" / "20260303T000000Z-r0003.json");
            broken << "{ \"format\": \"snapid-run\", ";
        }

        snapid::studio::MessageLog messages;
        MainWindow window({}, &messages);
        window.setInteractive(false);
        window.show();
        auto* panel = window.findChild<RunPanel*>();
        QVERIFY(panel);
        QSignalSpy loaded(panel, &RunPanel::earlierRunsLoaded);
        QVERIFY(window.openProject(folder));
        QVERIFY(loaded.wait(5000));
        QCOMPARE(panel->earlierRuns().size(), std::size_t(2));

        auto* runs = panel->findChild<QListWidget*>(QStringLiteral("runsList"));
        QCOMPARE(runs->count(), 2);
        QVERIFY2(runs->item(0)->text().startsWith(QStringLiteral("r0002")), qPrintable(runs->item(0)->text()));
        QVERIFY(runs->item(0)->text().contains(QStringLiteral("stopped")));
        const QString first = runs->item(1)->text();
        QVERIFY2(first.startsWith(QStringLiteral("r0001")) && first.contains(QStringLiteral("2026-03-01")) &&
                     first.contains(QStringLiteral("state 7")) && first.contains(QStringLiteral("simulated (seated)")),
                 qPrintable(first));
        // The broken file is named in the message log (and skipped).
        QTRY_VERIFY(std::any_of(messages.entries().begin(), messages.entries().end(), [](const snapid::studio::LogEntry& e) {
            return e.level == QtWarningMsg && e.text.contains(QStringLiteral("20260303T000000Z-r0003.json"));
        }));

        // Selecting the earlier run shows its decision and plan again; it cannot be simulated.
        runs->setCurrentRow(1);
        const QString banner = panel->findChild<QLabel*>(QStringLiteral("decisionBanner"))->text();
        QVERIFY2(banner.startsWith(QStringLiteral("State 7: dx > 0, dθz < 0 — p 0.72")), qPrintable(banner));
        auto* plan = panel->findChild<QListWidget*>(QStringLiteral("planList"));
        QCOMPARE(plan->count(), int(simulated.plan->steps.size()));
        QVERIFY(plan->item(0)->text().contains(QStringLiteral("back off")));
        QVERIFY(panel->findChild<QLabel*>(QStringLiteral("runOutcomeLabel"))->text().contains(QStringLiteral("seated")));
        QVERIFY(!panel->findChild<QPushButton*>(QStringLiteral("simulateButton"))->isEnabled());
        runs->setCurrentRow(0);
        QVERIFY(panel->findChild<QLabel*>(QStringLiteral("decisionBanner"))->text().contains(QStringLiteral("no decision")));
        QCOMPARE(plan->count(), 0);
    }

    // A start pose taught in the collection wizard is where a run starts too, so a model trained
    // on that campaign identifies from the pose its trials had.
    void runStartsFromTheTaughtStartPose() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_project));
        snapid::studio::setTaughtStartPoseShift(*window.project(), {.dx_mm = 1.0});
        window.saveProject();
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        RunPanel* panel = openRunPanel(window, 0.0, 0.0, 2);
        QVERIFY(panel);
        QTRY_VERIFY(panel->findChild<QLabel*>(QStringLiteral("runCellLabel"))->text().contains(QStringLiteral("taught")));
        QVERIFY(runAndIdentify(panel));
        const auto* run = panel->currentRun();
        QCOMPARE(run->startPoseShift.dx_mm, 1.0);
        // The commanded offset is 0: the tool stands 1 mm out in x, where the taught pose is.
        QVERIFY2(std::abs(run->decisionPose.position_mm.x() - 1.0) < 0.05,
                 qPrintable(QString::number(run->decisionPose.position_mm.x())));
        snapid::studio::setTaughtStartPoseShift(*window.project(), {});
        window.saveProject();
    }
};

QTEST_MAIN(TestStudioRun)
#include "tst_studio_run.moc"
