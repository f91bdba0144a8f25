// SPDX-License-Identifier: Apache-2.0
// The Studio's safety chain on the virtual cell (issue 14), driven as a user would:
// - a Stop that comes between two motions of a job is not lost: the latch refuses the next motion;
// - every motion the Studio commands (Run insertion, Run One Trial, jog, go to the start pose, a
//   collection trial, Simulate, Execute) passes the cell's safety envelope: on a cell whose limits
//   refuse it, each is refused naming the limit and the arm does not move;
// - a plan is refused, nothing moving, once the arm has moved since its decision (the r0005:
//   Run One Trial after an identification, then Simulate), and when the arm is found elsewhere;
// - closing the window during a run asks first, then stops the arm and logs the run as stopped;
// - SIGTERM to a Studio process mid-run stops the arm, logs the run as stopped with what was done
//   and exits normally; a run a killed Studio left "running" is listed as interrupted.
// The Studio processes are this test binary run again (SNAPID_SAFETY_CHILD_PROJECT set).
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "SafetyStopBar.h"
#include "StudioStatusBar.h"
#include "TerminationSignals.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/run/RunPanel.h"
#include "workflows/run/RunRecord.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "cell/SafetyEnvelope.h"
#include "cell/VirtualCell.h"
#include "method/AllocatorTuning.h"
#include "method/Dataset.h"
#include "project/Project.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

namespace fs = std::filesystem;
using snapid::studio::CellSession;
using snapid::studio::MainWindow;
using snapid::studio::run::RunPanel;
using snapid::studio::run::RunStatus;
using snapid::test::child;
using snapid::test::click;

namespace {

constexpr const char* kChildProjectVariable = "SNAPID_SAFETY_CHILD_PROJECT";
constexpr const char* kChildSettingsVariable = "SNAPID_SAFETY_CHILD_SETTINGS";

nlohmann::json readJson(const QString& file) {
    std::ifstream in(file.toStdString());
    return nlohmann::json::parse(in, nullptr, false);
}

/// The run logs of the project (runs/*.json), as parsed now.
std::vector<std::pair<QString, nlohmann::json>> runLogs(const QString& project) {
    std::vector<std::pair<QString, nlohmann::json>> logs;
    const QDir dir(project + QStringLiteral("/runs"));
    for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        logs.emplace_back(dir.filePath(name), readJson(dir.filePath(name)));
    return logs;
}

/// The log of run `id` once it holds `status` (written off the GUI thread).
nlohmann::json logWithStatus(const QString& project, const QString& id, const std::string& status) {
    nlohmann::json found;
    (void)QTest::qWaitFor([&] {
        for (const auto& [file, log] : runLogs(project))
            if (!log.is_discarded() && log.value("id", std::string()) == id.toStdString()) found = log;
        return !found.is_null() && found.value("status", std::string()) == status;
    }, 10000);
    return found;
}

Eigen::Vector3d tcpOf(MainWindow& window) { return snapid::test::virtualTcp_mm(window); }

/// A virtual cell description with these safety limits (the rest the virtual cell's).
QString writeVirtualCell(const QString& folder, const char* name, const nlohmann::json& safety) {
    const QString path = folder + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".json");
    std::ofstream out(path.toStdString());
    out << nlohmann::json{{"format", "snapid-cell"}, {"version", 1}, {"kind", "virtual"}, {"name", name}, {"safety", safety}}.dump(2);
    return path;
}

/// The Run dock's panel (Cell ▸ Run Insertion…) with the offset and seed set.
RunPanel* openRunPanel(MainWindow& window, double dx, double dth, int seed) {
    auto* action = window.findChild<QAction*>(QStringLiteral("runInsertionAction"));
    if (!action) return nullptr;
    action->trigger();
    auto* panel = window.findChild<RunPanel*>();
    if (!panel) return nullptr;
    panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"))->setValue(dx);
    panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"))->setValue(dth);
    panel->findChild<QSpinBox*>(QStringLiteral("runSeedSpin"))->setValue(seed);
    return panel;
}

QString outcomeText(RunPanel* panel) { return panel->findChild<QLabel*>(QStringLiteral("runOutcomeLabel"))->text(); }

/// The child: a Studio (this binary) on the project that starts an insertion in the Run dock,
/// paced slower than the wall clock, and runs until a signal ends it.
int runInsertionUntilSignalled(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, qEnvironmentVariable(kChildSettingsVariable));
    QCoreApplication::setOrganizationName(QStringLiteral("SnapIDTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_studio_safety_child"));
    // As main.cpp does: SIGTERM stops the arm and quits in order.
    snapid::studio::TerminationSignals termination;
    MainWindow window;
    window.setInteractive(false);
    QObject::connect(&termination, &snapid::studio::TerminationSignals::terminationRequested, &window,
                     &MainWindow::quitWithoutAsking);
    window.show();
    if (!window.openProject(qEnvironmentVariable(kChildProjectVariable))) return 2;
    window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 0.5);
    RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
    if (!panel) return 2;
    QTimer::singleShot(200, panel, [panel] {
        if (!panel->runInsertion()) QCoreApplication::exit(3);
    });
    return app.exec();
}

} // namespace

class TestStudioSafety : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _folder;
    QString _project;

    /// A window on the project with the cell `cellFile` open, its virtual cell as fast as it computes.
    std::unique_ptr<MainWindow> openOnCell(const QString& cellFile) {
        snapid::studio::StudioOptions options;
        options.cell = cellFile;
        auto window = std::make_unique<MainWindow>(options);
        window->setInteractive(false);
        window->show();
        if (!window->openProject(_project)) return nullptr;
        window->cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
        return window;
    }

    /// How many dialogs with this title were shown (the project's resume offer may be among them).
    int seenTitled(const QString& title) {
        return static_cast<int>(std::count_if(dialogs().seen().begin(), dialogs().seen().end(),
                                               [&](const auto& d) { return d.title == title; }));
    }

    /// The wizard's cell check as the operator passes it: zero, confirm the start pose, on to the run.
    static snapid::studio::CollectionRunPage* passCellCheck(snapid::studio::CollectionWizard* wizard) {
        click(child<QPushButton>(wizard, "zeroSensorButton"));
        if (!QTest::qWaitFor([&] { return child<QLabel>(wizard, "checkZero")->text().contains(QStringLiteral("zeroed")); }, 5000))
            return nullptr;
        child<QCheckBox>(wizard, "startPoseConfirmed")->setChecked(true);
        if (!QTest::qWaitFor([&] { return wizard->button(QWizard::CommitButton)->isEnabled(); }, 5000)) return nullptr;
        wizard->next();
        return child<snapid::studio::CollectionRunPage>(wizard, "collectionRunPage");
    }

    bool runAndIdentify(RunPanel* panel) {
        QSignalSpy identified(panel, &RunPanel::runIdentified);
        if (!QTest::qWaitFor([panel] { return panel->runBlocker().isEmpty(); }, 5000)) return false;
        if (!panel->runInsertion()) return false;
        return identified.wait(30000);
    }

    /// A Studio child process on `project` running an insertion; started once its run is logged
    /// as running and the arm has had time to move.
    bool startChildMidRun(QProcess& studio, const QString& project, const QString& settings, QString* runId) {
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QLatin1String(kChildProjectVariable), project);
        environment.insert(QLatin1String(kChildSettingsVariable), settings);
        studio.setProcessEnvironment(environment);
        studio.setProcessChannelMode(QProcess::ForwardedChannels);
        const std::size_t before = runLogs(project).size();
        studio.start(QCoreApplication::applicationFilePath(), {});
        if (!studio.waitForStarted(10000)) return false;
        if (!QTest::qWaitFor([&] { return runLogs(project).size() > before || studio.state() != QProcess::Running; }, 30000))
            return false;
        QTest::qWait(1500); // under way: reset, the approach, the insertion (paced at half speed)
        const auto logs = runLogs(project);
        const auto& log = logs.back().second;
        *runId = QString::fromStdString(log.value("id", std::string()));
        return studio.state() == QProcess::Running && log.value("status", std::string()) == "running";
    }

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_safety"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_folder.isValid());
        _project = _folder.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(_project.toStdString(), "safety test");
    }

    void init() {
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Cancel);
        // The refused campaign of everyMotion… would be offered for a resume (and resumed).
        QDir(_project + QStringLiteral("/datasets/refused")).removeRecursively();
    }

    // The issue: "A Stop that arrives between the runner's cancel check and the next move's start
    // is cleared by that move." Here the job does not even look at its cancel flag.
    void aStopBetweenTwoMotionsIsNotLost() {
        MainWindow window;
        window.show();
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
        CellSession& session = window.cellSession();
        QSignalSpy finished(&session, &CellSession::jobFinished);
        std::atomic<bool> between{false};
        const auto start = tcpOf(window);
        QVERIFY(session.runJob(QStringLiteral("test: two moves"), [&](const snapid::cell::CellDevices& devices, const std::atomic<bool>&) {
            snapid::cell::RelativeMove up;
            up.dz_mm = -1.0;
            devices.arm.moveRelative(up, {});
            between = true;
            std::this_thread::sleep_for(std::chrono::milliseconds(500)); // the Stop comes now
            devices.arm.moveRelative(up, {});
        }));
        QTRY_VERIFY_WITH_TIMEOUT(between.load(), 10000);
        window.stopAction()->trigger();
        QVERIFY(finished.wait(10000));
        QCOMPARE(finished.front().at(1).toBool(), true); // stopped
        const QString error = finished.front().at(2).toString();
        QVERIFY2(error.contains(QLatin1String(CellSession::kStopReason)), qPrintable(error));
        QVERIFY2(std::abs((tcpOf(window) - start).z() + 1.0) < 0.05, "only the first move ran");
        // The status bar shows the latch and its Acknowledge button; the button clears it.
        auto* bar = window.studioStatusBar()->safetyStopBar();
        QTRY_VERIFY(bar->isVisible());
        QVERIFY2(bar->text().contains(QStringLiteral("Stop pressed")), qPrintable(bar->text()));
        auto* acknowledge = bar->findChild<QPushButton*>(QStringLiteral("acknowledgeSafetyStopButton"));
        QTRY_VERIFY(acknowledge->isEnabled());
        click(acknowledge);
        QVERIFY(!session.needsUser());
    }

    // Each motion command on a cell whose speed limits refuse every move: refused naming the
    // limit, the arm where it was. (A command whose motion did not reach the safe arm would move.)
    void everyMotionTheStudioCommandsPassesTheEnvelope() {
        auto opened = openOnCell(writeVirtualCell(_folder.path(), "slow", {{"maxSpeed_mm_s", 0.5}, {"maxInsertionSpeed_mm_s", 0.5}}));
        QVERIFY(opened);
        MainWindow& window = *opened;
        CellSession& session = window.cellSession();
        QCOMPARE(session.safetyLimits().maxSpeed_mm_s, 0.5);
        const auto refusedBySpeed = [](const QString& why) {
            return why.contains(QStringLiteral("maxSpeed_mm_s")) || why.contains(QStringLiteral("maxInsertionSpeed_mm_s"));
        };
        const Eigen::Vector3d home = tcpOf(window);
        auto unmoved = [&] { return (tcpOf(window) - home).norm() < 1e-6; };

        // Run dock: the insertion.
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(panel);
        QSignalSpy jobs(&session, &CellSession::jobFinished);
        QVERIFY(panel->runInsertion());
        QVERIFY(jobs.wait(10000));
        QVERIFY2(refusedBySpeed(jobs.front().at(2).toString()), qPrintable(jobs.front().at(2).toString()));
        QCOMPARE(panel->currentRun()->status, RunStatus::Failed);
        QVERIFY(unmoved());

        // Toolbar: Run One Trial.
        QSignalSpy trials(&session, &CellSession::trialFinished);
        QTRY_VERIFY(window.runTrialAction()->isEnabled());
        QVERIFY(window.runOneTrial());
        QVERIFY(trials.wait(10000));
        const auto trial = trials.front().front().value<snapid::studio::TrialRunResult>();
        QCOMPARE(trial.end, snapid::studio::TrialRunResult::End::Failed);
        QVERIFY2(refusedBySpeed(trial.message), qPrintable(trial.message));
        QVERIFY(unmoved());

        // The collection wizard: jog, go to the start pose, a trial.
        snapid::studio::CollectionWizard* wizard = snapid::test::openCollectionWizard(window);
        QVERIFY(wizard);
        snapid::test::setLinePlan(*wizard, "refused", 1.0);
        wizard->next();
        QCOMPARE(wizard->currentId(), int(snapid::studio::CollectionWizard::CellCheckPageId));
        auto* jogState = child<QLabel>(wizard, "jogState");
        for (const char* button : {"jogXPlus", "jogDown", "jogHome"}) {
            QTRY_VERIFY(child<QPushButton>(wizard, button)->isEnabled());
            jobs.clear();
            click(child<QPushButton>(wizard, button));
            QVERIFY2(jobs.wait(10000), button);
            QTRY_VERIFY2(refusedBySpeed(jogState->text()), qPrintable(jogState->text()));
            QVERIFY2(unmoved(), button);
        }
        auto* run = passCellCheck(wizard);
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == snapid::studio::CollectionRunPage::State::Paused, 10000);
        const QString status = child<QLabel>(wizard, "collectionStatus")->text();
        QVERIFY2(refusedBySpeed(status), qPrintable(status));
        QVERIFY(unmoved());
        wizard->close();
    }

    // The Run dock wraps the safe arm in the taught start pose's arm: the recovery runner still
    // finds the envelope, and a step over the cell's maxRecoveryStepX_mm is refused, as in the CLI.
    void recoveryStepsAreCheckedAgainstTheCellsLimits() {
        auto opened = openOnCell(writeVirtualCell(_folder.path(), "small-steps", {{"maxRecoveryStepX_mm", 0.5}}));
        QVERIFY(opened);
        MainWindow& window = *opened;
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(runAndIdentify(panel));
        const auto* run = panel->currentRun();
        QCOMPARE(run->insertion->decision.state, 7);
        const snapid::MotionStep shift = run->plan->steps.at(1);
        QCOMPARE(shift.dx_mm, -1.0);
        // The same verdict the CLI's runner gets from the envelope.
        const std::string expected = snapid::cell::SafetyEnvelope(window.cellSession().safetyLimits()).checkRecoveryStep(shift).reason;
        QVERIFY(!expected.empty());

        QSignalSpy ended(panel, &RunPanel::runEnded);
        QTRY_VERIFY(!window.cellSession().isBusy());
        QVERIFY(panel->simulate());
        QVERIFY(ended.wait(20000));
        QCOMPARE(panel->currentRun()->status, RunStatus::Failed);
        QVERIFY2(panel->currentRun()->message.contains(QString::fromStdString(expected)), qPrintable(panel->currentRun()->message));
        const QString outcome = outcomeText(panel);
        QVERIFY2(outcome.contains(QStringLiteral("maxRecoveryStepX_mm")) && !outcome.contains(QStringLiteral("Simulating")),
                 qPrintable(outcome));
        // The shift was not made: the tool stands at the offset's x still.
        QVERIFY2(std::abs(tcpOf(window).x() - run->decisionPose.position_mm.x()) < 0.05, "the refused shift did not move");

        // Execute, confirmed: the same refusal.
        QVERIFY(runAndIdentify(panel));
        QTRY_VERIFY(!window.cellSession().isBusy());
        const double x_mm = tcpOf(window).x();
        dialogs().setAnswer(QMessageBox::Yes);
        ended.clear();
        QVERIFY(panel->execute());
        QCOMPARE(seenTitled(QStringLiteral("Execute the recovery plan")), 1);
        QVERIFY(ended.wait(20000));
        QCOMPARE(panel->currentRun()->status, RunStatus::Failed);
        QVERIFY2(panel->currentRun()->message.contains(QString::fromStdString(expected)), qPrintable(panel->currentRun()->message));
        QVERIFY(std::abs(tcpOf(window).x() - x_mm) < 0.05);
    }

    // The r0005: identified state 7, then Run One Trial at dx -2, then Simulate and Execute
    // on the old run: refused with the reason, nothing moves, no "Simulating the plan…" left.
    void aPlanIsRefusedOnceTheArmHasMoved() {
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(window.openProject(_project));
        CellSession& session = window.cellSession();
        session.virtualCell().setPacing(snapid::cell::Pacing::Fast);
        RunPanel* panel = openRunPanel(window, 1.5, -1.5, 2);
        QVERIFY(runAndIdentify(panel));
        const QString id = panel->currentRun()->id;
        QCOMPARE(panel->currentRun()->insertion->decision.state, 7);
        auto* simulateButton = panel->findChild<QPushButton*>(QStringLiteral("simulateButton"));
        QTRY_VERIFY(simulateButton->isEnabled());

        QSignalSpy trials(&session, &CellSession::trialFinished);
        QVERIFY(session.runTrial(QStringLiteral("live-1"), {.dx_mm = -2.0}, 7));
        QVERIFY(trials.wait(20000));
        QCOMPARE(panel->currentRun()->status, RunStatus::Discarded);
        QVERIFY2(panel->currentRun()->message.contains(QStringLiteral("Run One Trial")), qPrintable(panel->currentRun()->message));
        QTRY_VERIFY(!simulateButton->isEnabled());
        QVERIFY2(simulateButton->toolTip().contains(QStringLiteral("discarded")), qPrintable(simulateButton->toolTip()));
        const Eigen::Vector3d after = tcpOf(window);
        QVERIFY(!panel->simulate());
        QVERIFY(!panel->execute());
        QCOMPARE(seenTitled(QStringLiteral("Execute the recovery plan")), 0); // not even the confirmation
        QVERIFY(!session.isBusy());
        QVERIFY((tcpOf(window) - after).norm() < 1e-9);
        QVERIFY2(outcomeText(panel).contains(QStringLiteral("discarded")) && !outcomeText(panel).contains(QStringLiteral("Simulating")),
                 qPrintable(outcomeText(panel)));
        QCOMPARE(logWithStatus(_project, id, "discarded").value("status", std::string()), std::string("discarded"));

        // Moved by something the Studio did not command (a jog on the pendant): the plan's job
        // finds the arm away from the decision pose and refuses before any motion.
        QVERIFY(runAndIdentify(panel));
        const QString second = panel->currentRun()->id;
        QTRY_VERIFY(!session.isBusy());
        snapid::cell::RelativeMove up; // straight out of the part: no contact on the way
        up.dz_mm = -2.0;
        session.virtualCell().safeArm().moveRelative(up, {});
        const Eigen::Vector3d moved = tcpOf(window);
        QCOMPARE(panel->currentRun()->status, RunStatus::Identified);
        QSignalSpy jobs(&session, &CellSession::jobFinished);
        QVERIFY(panel->simulate());
        QVERIFY(jobs.wait(10000));
        QTRY_COMPARE(panel->currentRun()->status, RunStatus::Discarded);
        const QString reason = panel->currentRun()->message;
        QVERIFY2(reason.startsWith(QStringLiteral("Refused, nothing moved: the arm is 2.00 mm")), qPrintable(reason));
        QCOMPARE(outcomeText(panel), reason);
        QVERIFY((tcpOf(window) - moved).norm() < 1e-9);
        QCOMPARE(logWithStatus(_project, second, "discarded").value("message", std::string()), reason.toStdString());
    }

    void closingDuringARunAsksThenStopsTheArmAndLogsTheRun() {
        auto window = std::make_unique<MainWindow>();
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openProject(_project));
        CellSession& session = window->cellSession();
        session.virtualCell().setPacing(snapid::cell::Pacing::RealTime, 0.5);
        RunPanel* panel = openRunPanel(*window, 1.5, -1.5, 2);
        QTRY_VERIFY(panel->runBlocker().isEmpty());
        const Eigen::Vector3d start = tcpOf(*window);
        QVERIFY(panel->runInsertion());
        const QString id = panel->currentRun()->id;
        QTRY_VERIFY_WITH_TIMEOUT((tcpOf(*window) - start).norm() > 0.5, 10000);

        // Cancel: the window stays and the run goes on.
        dialogs().setAnswer(QMessageBox::Cancel);
        QVERIFY(!window->close());
        QCOMPARE(seenTitled(QStringLiteral("Quit during a motion")), 1);
        QVERIFY(window->isVisible());
        QVERIFY(session.isBusy());
        QCOMPARE(panel->currentRun()->status, RunStatus::Running);

        // Stop the arm and quit: the run ends as stopped, logged with what was done, then the window goes.
        dialogs().setAnswer(QMessageBox::Yes);
        window->close();
        QTRY_VERIFY_WITH_TIMEOUT(!window->isVisible(), 15000);
        QVERIFY(!session.isBusy());
        QVERIFY(session.needsUser());
        window.reset(); // the log writer finishes
        const auto log = logWithStatus(_project, id, "stopped");
        QCOMPARE(log.value("status", std::string()), std::string("stopped"));
        QVERIFY2(log.value("message", std::string()).find("closed during a motion") != std::string::npos, log.dump().c_str());
        QVERIFY(log.contains("steps_done") && !log.at("steps_done").empty());
    }

    // A collection trial that awaits its outcome is not a motion, but closing would lose it: the
    // close asks as during a motion; Cancel keeps the window, Record writes the trial (with the
    // outcome selected in the wizard and a note why) before the window goes.
    void closingWhileATrialAwaitsItsOutcomeAsksAndKeepsTheTrial() {
        const QString project = snapid::test::makeCollectionProject(_folder, QStringLiteral("pending-outcome"));
        auto window = std::make_unique<MainWindow>();
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QVERIFY(window->openProject(project));
        window->cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
        snapid::studio::CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        snapid::test::setLinePlan(*wizard, "pending", 1.0);
        wizard->next();
        auto* run = passCellCheck(wizard);
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == snapid::studio::CollectionRunPage::State::WaitingForOutcome, 15000);
        QVERIFY(!window->cellSession().isBusy());
        const fs::path dataset = fs::path(project.toStdString()) / "datasets" / "pending";

        dialogs().setAnswer(QMessageBox::Cancel);
        QVERIFY(!window->close());
        QCOMPARE(seenTitled(QStringLiteral("Quit with a trial to confirm")), 1);
        QVERIFY(window->isVisible());
        QCOMPARE(run->state(), snapid::studio::CollectionRunPage::State::WaitingForOutcome);

        dialogs().setAnswer(QMessageBox::Yes);
        window->close();
        QTRY_VERIFY_WITH_TIMEOUT(!window->isVisible(), 15000);
        QCOMPARE(seenTitled(QStringLiteral("Quit with a trial to confirm")), 2);
        QVERIFY(!window->cellSession().isBusy()); // no next trial started
        window.reset();
        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), size_t(1));
        const std::string note = d.trials.front().raw.value("note", std::string());
        QVERIFY2(note.find("confirmed when the Studio was closed") != std::string::npos, note.c_str());
    }

    void sigtermToAStudioMidRunStopsTheArmAndLogsTheRun() {
        QProcess studio;
        QString id;
        QVERIFY(startChildMidRun(studio, _project, _folder.filePath(QStringLiteral("child-term")), &id));
        studio.terminate(); // SIGTERM
        QVERIFY(studio.waitForFinished(20000));
        QCOMPARE(studio.exitStatus(), QProcess::NormalExit);
        QCOMPARE(studio.exitCode(), 0);
        const auto log = logWithStatus(_project, id, "stopped");
        QCOMPARE(log.value("status", std::string()), std::string("stopped"));
        QVERIFY2(log.value("message", std::string()).find("SIGTERM") != std::string::npos, log.dump().c_str());
        QVERIFY(log.contains("steps_done") && !log.at("steps_done").empty());
        QCOMPARE(log.at("steps_done").front().value("kind", std::string()), std::string("reset"));
    }

    void aRunAKilledStudioLeftRunningIsListedAsInterrupted() {
        QProcess studio;
        QString id;
        QVERIFY(startChildMidRun(studio, _project, _folder.filePath(QStringLiteral("child-kill")), &id));
        studio.kill(); // SIGKILL: no handler, no log written after
        QVERIFY(studio.waitForFinished(10000));
        QCOMPARE(logWithStatus(_project, id, "running").value("status", std::string()), std::string("running"));

        MainWindow window;
        window.setInteractive(false);
        window.show();
        auto* panel = window.findChild<RunPanel*>();
        QSignalSpy loaded(panel, &RunPanel::earlierRunsLoaded);
        QVERIFY(window.openProject(_project));
        QVERIFY(loaded.wait(10000));
        auto* runs = panel->findChild<QListWidget*>(QStringLiteral("runsList"));
        int row = -1;
        for (int r = 0; r < runs->count(); ++r)
            if (runs->item(r)->text().startsWith(id)) row = r;
        QVERIFY(row >= 0);
        QVERIFY2(runs->item(row)->text().contains(QStringLiteral("interrupted")), qPrintable(runs->item(row)->text()));
        runs->setCurrentRow(row);
        QVERIFY2(outcomeText(panel).contains(QStringLiteral("ended during this run")), qPrintable(outcomeText(panel)));
    }
};

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsSet(kChildProjectVariable)) return runInsertionUntilSignalled(argc, argv);
    QApplication app(argc, argv);
    TestStudioSafety test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_studio_safety.moc"
