// SPDX-License-Identifier: Apache-2.0
// A new user's first hour (issue 16, "Done when"), driven only through what the window shows: a
// first start shows the Getting started checklist; its New Project button and the file dialog make
// a project; the toolbar's Collect Data runs a campaign through the wizard on the virtual cell; the
// toolbar's Retrain & Deploy (enabled right after the wizard) deploys model 1; the toolbar's Run
// Insertion opens the Run dock, where an insertion at an offset is identified and Simulate, then a
// second run's Execute, seat the part. Each step's visible state is checked (the checklist's
// ticks, the enabled buttons, the status bar's model, the Run dock's outcome).
//
// Not only a test: SNAPID_WALK_DIR=/tmp/walk saves a screenshot of every step there (the window,
// the wizard and the whole screen); SNAPID_WALK_LANGUAGE=ja walks in Japanese; SNAPID_WALK_PAPER_PLAN=1
// keeps the wizard's default plan (the paper's 81 offsets) instead of the small one, and
// SNAPID_WALK_PLAN=range,step,repeats,probing (mm and deg; 1 or 0) sets another grid.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "StudioStatusBar.h"
#include "StudioTranslations.h"
#include "ViewDock.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/retrain/RetrainWorkflow.h"
#include "workflows/run/RunPanel.h"
#include "workflows/run/RunRecord.h"
#include "workflows/run/RunSession.h"

#include "cell/VirtualCell.h"
#include "method/AllocatorTuning.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QGuiApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <memory>

using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::studio::RetrainWorkflow;
using snapid::studio::run::RunPanel;
using snapid::test::child;
using snapid::test::click;
using snapid::test::typeInto;

namespace {

constexpr int kTrialTimeout_ms = 20000;
constexpr int kTrainingTimeout_ms = 60000;

/// SNAPID_WALK_DIR set: `widget` and the whole screen as the user sees them, as NN-name.png.
void shoot(QWidget* widget, const char* name) {
    const QString folder = qEnvironmentVariable("SNAPID_WALK_DIR");
    if (folder.isEmpty() || !widget) return;
    QTest::qWait(400); // let the layout settle and the views repaint
    widget->grab().save(folder + QLatin1Char('/') + QLatin1String(name) + QStringLiteral(".png"));
    if (QScreen* screen = QGuiApplication::primaryScreen())
        screen->grabWindow(0).save(folder + QLatin1Char('/') + QLatin1String(name) + QStringLiteral("-screen.png"));
}

/// The toolbar's button for the window's action `name` (the user clicks it).
QToolButton* toolbarButton(MainWindow& window, const char* name) {
    auto* action = window.findChild<QAction*>(QLatin1String(name));
    return action ? qobject_cast<QToolButton*>(window.mainToolBar()->widgetForAction(action)) : nullptr;
}

QString tick(QDockWidget* checklist, int step) {
    auto* label = checklist->findChild<QLabel*>(QStringLiteral("startStepTick%1").arg(step));
    return label ? label->text() : QString();
}

} // namespace

class TestStudioFirstHour : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_first_hour"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_dir.isValid());
        const QString language = qEnvironmentVariable("SNAPID_WALK_LANGUAGE");
        if (!language.isEmpty()) QVERIFY(!_translations.install(QLocale(language)).isEmpty());
    }

    void aNewUserGoesFromAFirstStartToASeatedRecovery() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast); // the walk's only shortcut: time
        auto* checklist = window.findChild<QDockWidget*>(QStringLiteral("startChecklist"));
        QVERIFY(checklist);
        QTRY_VERIFY(checklist->isVisible() && !checklist->visibleRegion().isEmpty());
        for (int step = 1; step <= 4; ++step) QCOMPARE(tick(checklist, step), QStringLiteral("○"));
        shoot(&window, "01-first-start");
        // Every step's button is in view (the checklist is not scrolled), the trial browser too.
        for (auto* button : checklist->findChildren<QToolButton*>())
            QTRY_VERIFY2(!button->visibleRegion().isEmpty(), qPrintable(button->text()));
        QVERIFY(!window.dock(QStringLiteral("trialBrowser"))->visibleRegion().isEmpty());
        shoot(&window, "01-first-start");

        newProjectFromTheChecklist(window, checklist);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(tick(checklist, 1), QStringLiteral("✔"));
        shoot(&window, "03-project-created");

        collectThroughTheWizard(window);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(tick(checklist, 2), QStringLiteral("✔"));
        QVERIFY(toolbarButton(window, "retrainDeployAction")->isEnabled());
        shoot(&window, "09-collected");

        retrainAndDeploy(window);
        if (QTest::currentTestFailed()) return;
        QCOMPARE(tick(checklist, 3), QStringLiteral("✔"));

        runUntilSeated(window);
    }

private:
    /// Step 1: the checklist's New Project, a new folder typed into the file dialog.
    void newProjectFromTheChecklist(MainWindow& window, QDockWidget* checklist) {
        QToolButton* newProject = nullptr;
        for (auto* button : checklist->findChildren<QToolButton*>())
            if (button->defaultAction()->objectName() == QLatin1String("newProjectAction")) newProject = button;
        QVERIFY(newProject);
        _project = _dir.filePath(QStringLiteral("first-hour"));
        dialogs().setActive(false);
        bool typed = false;
        QString nameLabel, acceptText;
        QTimer poll; // the dialog is modal: it is filled in from the event loop it runs
        poll.setInterval(50);
        connect(&poll, &QTimer::timeout, this, [&] {
            auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
            if (!dialog || !dialog->isVisible()) return;
            poll.stop();
            shoot(dialog, "02-new-project-dialog");
            // It asks for a folder, not a file to save.
            if (auto* label = dialog->findChild<QLabel*>(QStringLiteral("fileNameLabel"))) nameLabel = label->text();
            acceptText = dialog->labelText(QFileDialog::Accept);
            auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            if (!name) return dialog->reject();
            QTest::qWait(200); // the folder view fills in the background
            name->clear();
            QTest::keyClicks(name, _project);
            if (QWidget* popup = QApplication::activePopupWidget()) popup->close(); // the completer's
            // The accept button, as a user clicks it (Return would go to the completer's list).
            for (auto* button : dialog->findChildren<QPushButton*>())
                if (button->text().remove(QLatin1Char('&')) == acceptText.remove(QLatin1Char('&')) && button->isEnabled()) {
                    typed = true;
                    QTest::mouseClick(button, Qt::LeftButton);
                    return;
                }
            dialog->reject();
        });
        poll.start();
        click(newProject); // returns once the dialog has closed
        poll.stop();
        dialogs().setActive(true);
        QVERIFY(typed);
        QCOMPARE(nameLabel, MainWindow::tr("New folder:"));
        QCOMPARE(acceptText, MainWindow::tr("Create Project").remove(QLatin1Char('&')));
        QTRY_VERIFY(window.project());
        QCOMPARE(QFileInfo(QString::fromStdString(window.project()->folder().string())).canonicalFilePath(),
                 QFileInfo(_project).canonicalFilePath());
    }

    /// Step 2: the toolbar's Collect Data; the plan, the cell check, every trial confirmed, Finish.
    void collectThroughTheWizard(MainWindow& window) {
        click(toolbarButton(window, "collectDataAction"));
        CollectionWizard* wizard = snapid::test::findCollectionWizard(window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        shoot(wizard, "04-wizard-plan");
        int trials = 81; // the paper's grid, the default
        if (qEnvironmentVariable("SNAPID_WALK_PAPER_PLAN").isEmpty()) {
            const QStringList plan = qEnvironmentVariable("SNAPID_WALK_PLAN", QStringLiteral("1,1,5,1")).split(QLatin1Char(','));
            // A small plan that passes the default gate: 3 x 3 offsets at 1 mm / 1 deg, five times.
            typeInto(child<QDoubleSpinBox>(wizard, "gridRangeX"), plan[0]);
            typeInto(child<QDoubleSpinBox>(wizard, "gridStepX"), plan[1]);
            typeInto(child<QDoubleSpinBox>(wizard, "gridRangeTheta"), plan[0]);
            typeInto(child<QDoubleSpinBox>(wizard, "gridStepTheta"), plan[1]);
            typeInto(child<QSpinBox>(wizard, "collectionRepeats"), plan[2]);
            if (plan[3] == QLatin1String("0")) click(child<QCheckBox>(wizard, "collectionProbing"));
            const int side = 2 * int(plan[0].toDouble() / plan[1].toDouble() + 0.5) + 1;
            trials = side * side * plan[2].toInt();
            shoot(wizard, "04b-wizard-small-plan");
        }
        QVERIFY(!child<QLabel>(wizard, "collectionPlanSizeWarning")->isVisible());
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));
        shoot(wizard, "05-wizard-cell-check");
        // As the page says: to the start pose, then zero, then confirm the pose.
        click(child<QPushButton>(wizard, "jogHome"));
        QTRY_VERIFY_WITH_TIMEOUT(!window.cellSession().isBusy(), 5000);
        QTRY_VERIFY(child<QPushButton>(wizard, "zeroSensorButton")->isEnabled());
        click(child<QPushButton>(wizard, "zeroSensorButton"));
        QTRY_VERIFY_WITH_TIMEOUT(!window.cellSession().isBusy(), 5000);
        click(child<QCheckBox>(wizard, "startPoseConfirmed"));
        QTRY_VERIFY(wizard->button(QWizard::CommitButton)->isEnabled());
        shoot(wizard, "05b-wizard-cell-checked");
        click(wizard->button(QWizard::CommitButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::RunPageId));

        auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
        for (int k = 0; k < trials; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == CollectionRunPage::State::WaitingForOutcome, kTrialTimeout_ms);
            if (k == 4) {
                // The trials recorded so far are listed in the trial browser, in view beside the checklist.
                auto* browser = window.dock(QStringLiteral("trialBrowser"));
                QVERIFY(browser->isVisible() && !browser->visibleRegion().isEmpty());
                QCOMPARE(window.dataset()->trials.size(), std::size_t(4));
                QVERIFY(!window.findChild<QDockWidget*>(QStringLiteral("startChecklist"))->visibleRegion().isEmpty());
                shoot(wizard, "06-wizard-run");
                shoot(&window, "06b-window-during-campaign");
            }
            click(child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == CollectionRunPage::State::Finished, kTrialTimeout_ms);
        shoot(wizard, "07-wizard-run-finished");
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::SummaryPageId));
        shoot(wizard, "08-wizard-summary");
        click(wizard->button(QWizard::FinishButton));
        QTRY_VERIFY(!wizard->isVisible());
        QVERIFY(window.dataset());
        QCOMPARE(window.dataset()->trials.size(), std::size_t(trials));
    }

    /// Step 3: the toolbar's Retrain & Deploy; the gate passes and the status bar shows model 1.
    void retrainAndDeploy(MainWindow& window) {
        auto* workflow = window.findChild<RetrainWorkflow*>(QStringLiteral("retrainWorkflow"));
        QVERIFY(workflow);
        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        click(toolbarButton(window, "retrainDeployAction"));
        QVERIFY(finished.wait(kTrainingTimeout_ms));
        shoot(&window, "10-retrained");
        QCOMPARE(finished.front().at(0).toString(), QStringLiteral("deployed"));
        QCOMPARE(finished.front().at(1).toInt(), 1);
        QVERIFY(dialogs().seen().isEmpty()); // the gate passed: nothing asked
        QVERIFY(window.model());
        auto* model = window.statusBar()->findChild<QLabel*>(QStringLiteral("statusModel"));
        QCOMPARE(model->text(), snapid::studio::StudioStatusBar::tr("Model: %1").arg(QStringLiteral("v0001")));
        shoot(&window, "10-deployed");
    }

    /// Step 4: the toolbar's Run Insertion; a run at an offset, Simulate; another run, Execute.
    void runUntilSeated(MainWindow& window) {
        click(toolbarButton(window, "runInsertionAction"));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("runPanel"));
        QVERIFY(dock);
        QTRY_VERIFY(dock->isVisible() && !dock->visibleRegion().isEmpty());
        auto* panel = dock->findChild<RunPanel*>();
        shoot(&window, "11-run-dock");

        using snapid::studio::run::RunSession;
        QString runId = insertAt(window, *panel, QStringLiteral("1.5"), QStringLiteral("-1.5"));
        QVERIFY(!runId.isEmpty());
        shoot(&window, "12-run-identified");
        // The decision and the next step are in view, in a dock as short as the default layout's.
        for (const char* name : {"decisionBanner", "planList", "simulateButton", "executeButton"})
            QVERIFY2(!child<QWidget>(panel, name)->visibleRegion().isEmpty(), name);
        QSignalSpy ended(panel, &RunPanel::runEnded);
        click(child<QPushButton>(panel, "simulateButton"));
        QVERIFY(ended.wait(kTrialTimeout_ms));
        QCOMPARE(panel->currentRun()->outcome(), QStringLiteral("seated"));
        // The insertions counted as `snapid run` counts them: the identified one and the retries.
        const int simulated = panel->currentRun()->simulation->attempts;
        QVERIFY(simulated >= 1);
        QCOMPARE(child<QLabel>(panel, "runOutcomeLabel")->text(),
                 RunSession::tr("Simulation: seated after %n insertion(s) — the plan recovers the part on the "
                                "virtual cell, where it has now been carried out (run a new insertion to try "
                                "again).", nullptr, simulated));
        QVERIFY2(child<QLabel>(panel, "runOutcomeLabel")->text().contains(QStringLiteral("after %1 insertion").arg(simulated)),
                 qPrintable(child<QLabel>(panel, "runOutcomeLabel")->text()));
        QVERIFY(!child<QWidget>(panel, "runOutcomeLabel")->visibleRegion().isEmpty());
        shoot(&window, "13-simulated-seated");

        runId = insertAt(window, *panel, QStringLiteral("-1"), QStringLiteral("1"));
        QVERIFY(!runId.isEmpty());
        shoot(&window, "14-run2-identified");
        const QString decision = child<QLabel>(panel, "decisionBanner")->text();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        click(child<QPushButton>(panel, "executeButton")); // the confirmation, answered Yes
        QTRY_VERIFY_WITH_TIMEOUT(!ended.isEmpty() && ended.back().at(0).toString() == runId, kTrialTimeout_ms);
        QCOMPARE(dialogs().seen().size(), 1);
        QCOMPARE(dialogs().seen().front().title, RunPanel::tr("Execute the recovery plan"));
        qInfo().noquote() << "The Execute confirmation:" << dialogs().seen().front().text; // for the walk's reader
        QVERIFY(!dialogs().seen().front().text.contains(QStringLiteral("  ("))); // a count without a unit: one space
        QCOMPARE(panel->currentRun()->outcome(), QStringLiteral("seated"));
        QCOMPARE(child<QLabel>(panel, "runOutcomeLabel")->text(),
                 RunSession::tr("Executed: seated after %n insertion(s).", nullptr, panel->currentRun()->execution->attempts));
        QCOMPARE(child<QLabel>(panel, "decisionBanner")->text(), decision); // not a retry's "probing …"
        QCOMPARE(tick(window.findChild<QDockWidget*>(QStringLiteral("startChecklist")), 4), QStringLiteral("✔"));
        shoot(&window, "15-executed-seated");
    }

    /// The offset typed into the Run dock, Run insertion clicked: the run's id once identified.
    QString insertAt(MainWindow& window, RunPanel& panel, const QString& dx, const QString& dtheta) {
        typeInto(child<QDoubleSpinBox>(&panel, "runDxSpin"), dx);
        typeInto(child<QDoubleSpinBox>(&panel, "runDthetaSpin"), dtheta);
        auto* run = child<QPushButton>(&panel, "runInsertionButton");
        if (!QTest::qWaitFor([&] { return run->isEnabled() && !window.cellSession().isBusy(); }, 5000)) return {};
        QSignalSpy identified(&panel, &RunPanel::runIdentified);
        QTest::mouseClick(run, Qt::LeftButton);
        if (!identified.wait(kTrialTimeout_ms)) return {};
        return identified.front().at(0).toString();
    }

    QTemporaryDir _dir;
    QString _project;
    snapid::studio::StudioTranslations _translations;
};

QTEST_MAIN(TestStudioFirstHour)
#include "tst_studio_first_hour.moc"
