// SPDX-License-Identifier: Apache-2.0
// The guided collection wizard driven by clicks and keys on the virtual cell: a 3 x 3 grid
// campaign writes a valid dataset with snapshots; skip, redo and pause; a campaign interrupted by
// closing the window is offered for resume and completes with nothing lost or doubled; the real
// cell's part supply prompts (the worker waits, the GUI answers, Stop cancels); and a campaign
// against the drivers' emulators (the emulated UR3 + FT300).
#include "CollectionTestSupport.h"
#include "EmulatedCellThread.h"
#include "GuiTestBase.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "StudioTranslations.h"
#include "ViewDock.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/DurationText.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/OffsetPlaneWidget.h"
#include "workflows/collection/CollectionWorkflow.h"
#include "workflows/collection/OperatorPartSupply.h"

#include "cell/CampaignState.h"
#include "cell/VirtualCell.h"
#include "cell/VirtualCellWorld.h"
#include "method/Dataset.h"
#include "project/Project.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialTableModel.h"

#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <QPointer>
#include <memory>
#include <set>

using snapid::studio::CellSession;
using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::studio::OperatorPartSupply;
using State = snapid::studio::CollectionRunPage::State;
namespace fs = std::filesystem;

namespace {

using snapid::test::child;
using snapid::test::click;
using snapid::test::readAll;
using snapid::test::typeInto;

/// With SNAPID_SCREENSHOT_DIR set, the wizard's pages are saved there for the user guide.
void screenshot(QWidget* widget, const char* name) {
    const QString folder = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
    if (folder.isEmpty()) return;
    QTest::qWait(300); // let the layout settle and the views repaint
    widget->grab().save(folder + QLatin1Char('/') + QLatin1String(name));
}

std::unique_ptr<MainWindow> openWindow(const QString& project) { return snapid::test::openCollectionWindow(project); }

} // namespace

class TestStudioCollection : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_collection"));
        QVERIFY(_dir.isValid());
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    void gridCampaignThroughTheWizardWritesADatasetWithSnapshots() {
        const QString folder = makeProject("grid");
        auto window = openWindow(folder);
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));

        // Plan: the paper's grid is the default (81 patterns); a 3 x 3 one at 1 mm / 1 deg here.
        auto* summary = child<QLabel>(wizard, "collectionPlanSummary");
        QVERIFY(summary->text().contains(QStringLiteral("81 trials")));
        screenshot(wizard, "studio-collection-plan.png");
        auto* name = child<QLineEdit>(wizard, "collectionDatasetName");
        name->selectAll();
        QTest::keyClicks(name, QStringLiteral("grid3"));
        typeInto(child<QDoubleSpinBox>(wizard, "gridRangeX"), QStringLiteral("1"));
        typeInto(child<QDoubleSpinBox>(wizard, "gridStepX"), QStringLiteral("1"));
        typeInto(child<QDoubleSpinBox>(wizard, "gridRangeTheta"), QStringLiteral("1"));
        typeInto(child<QDoubleSpinBox>(wizard, "gridStepTheta"), QStringLiteral("1"));
        click(child<QCheckBox>(wizard, "collectionProbing")); // off: shorter trials
        QVERIFY2(summary->text().contains(QStringLiteral("9 trials")), qPrintable(summary->text()));
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));

        // Cell check: connected, zero, jog (the virtual arm moves), back to start, confirm.
        QVERIFY(child<QLabel>(wizard, "checkRobot")->text().contains(QStringLiteral("connected")));
        QVERIFY(!wizard->button(QWizard::CommitButton)->isEnabled());
        click(child<QPushButton>(wizard, "zeroSensorButton"));
        QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>(wizard, "checkZero")->text().contains(QStringLiteral("zeroed")), 5000);
        QTRY_VERIFY(child<QPushButton>(wizard, "jogXPlus")->isEnabled());
        const Eigen::Vector3d p0 = tcp(*window);
        click(child<QPushButton>(wizard, "jogXPlus")); // the default step: 0.1 mm
        QTRY_VERIFY_WITH_TIMEOUT(!window->cellSession().isBusy(), 5000);
        QTRY_VERIFY(child<QPushButton>(wizard, "jogHome")->isEnabled());
        const double moved_mm = (tcp(*window) - p0).norm();
        QVERIFY2(std::abs(moved_mm - 0.1) < 0.02, qPrintable(QString::number(moved_mm)));
        click(child<QPushButton>(wizard, "jogHome"));
        QTRY_VERIFY_WITH_TIMEOUT(!window->cellSession().isBusy(), 5000);
        click(child<QCheckBox>(wizard, "startPoseConfirmed"));
        QTRY_VERIFY(wizard->button(QWizard::CommitButton)->isEnabled());
        click(wizard->button(QWizard::CommitButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::RunPageId));

        // Run: each trial stops by itself; the operator confirms the suggestion (a note on one).
        auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
        for (int k = 0; k < 9; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            if (k == 4) {
                // The virtual cell without pacing: well under a second per trial, not "0 s".
                const QString eta = child<QLabel>(wizard, "collectionEta")->text();
                QVERIFY2(eta.contains(QStringLiteral("per trial so far")) && !eta.contains(QStringLiteral("(0 s ")),
                         qPrintable(eta));
                QTest::keyClicks(child<QLineEdit>(wizard, "collectionNote"), QStringLiteral("checked by hand"));
                screenshot(wizard, "studio-collection-run.png");
                screenshot(window.get(), "studio-collection-window.png");
            }
            click(child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
        QVERIFY(child<QLabel>(wizard, "collectionProgressText")->text().startsWith(QStringLiteral("9 of 9")));
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::SummaryPageId));
        QVERIFY(child<QLabel>(wizard, "collectionCounts")->text().contains(QStringLiteral("9 recorded")));
        screenshot(wizard, "studio-collection-summary.png");
        // The coverage plot explains its markers.
        QCOMPARE(wizard->findChild<snapid::studio::OffsetPlaneWidget*>()->legendTexts().size(), 4);
        click(wizard->button(QWizard::FinishButton));

        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "grid3";
        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), size_t(9));
        std::set<std::pair<double, double>> offsets;
        int notes = 0;
        for (const auto& t : d.trials) {
            const fs::path snapshot = dataset / snapid::trialSnapshotFile(t.id);
            QVERIFY2(fs::exists(snapshot) && fs::file_size(snapshot) > 100, t.id.c_str());
            QVERIFY(t.state.has_value());
            offsets.insert({t.offset->dx_mm, t.offset->dtheta_z_deg});
            if (t.raw.contains("note")) ++notes;
        }
        QCOMPARE(offsets.size(), size_t(9));
        QCOMPARE(notes, 1);
        QCOMPARE(readAll(dataset / "trials" / (d.trials[0].id + ".jpg")).substr(0, 2), std::string("\xFF\xD8"));
        // Finish made it the project's active dataset.
        QTRY_VERIFY(window->dataset() && window->dataset()->trials.size() == 9);
        QCOMPARE(window->project()->activeDataset(), std::string("grid3"));
        // The new dataset can be trained at once: Retrain & Deploy is enabled without reopening.
        QVERIFY(window->findChild<QAction*>(QStringLiteral("retrainDeployAction"))->isEnabled());
    }

    // Sub-second durations (the virtual cell without pacing) keep a digit; the numbers are the
    // C locale's whatever the user's; Japanese words its units.
    void durationsUnderASecondAreShown() {
        using snapid::studio::durationText;
        QCOMPARE(durationText(0.3), QStringLiteral("0.3 s"));
        QCOMPARE(durationText(0.02), QStringLiteral("under 0.1 s"));
        QCOMPARE(durationText(4.4), QStringLiteral("4.4 s"));
        QCOMPARE(durationText(45.0), QStringLiteral("45 s"));
        QCOMPARE(durationText(600.0), QStringLiteral("10 min"));
        QCOMPARE(durationText(9000.0), QStringLiteral("2.5 h"));
        const QLocale before;
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QCOMPARE(durationText(0.3), QStringLiteral("0.3 s"));
        QLocale::setDefault(before);
        snapid::studio::StudioTranslations translations;
        QVERIFY(!translations.install(QLocale(QStringLiteral("ja"))).isEmpty());
        QCOMPARE(durationText(0.3), QStringLiteral("0.3 秒"));
        QCOMPARE(durationText(0.02), QStringLiteral("0.1 秒未満"));
    }

    void thePlaneLegendWrapsInsteadOfBeingCut() {
        snapid::studio::OffsetPlaneWidget plane;
        const auto rows = [&](int width) {
            plane.resize(width, 300);
            std::set<double> tops;
            for (const QRectF& item : plane.legendLayout()) {
                if (item.right() > width) return -1; // cut ("runni" on the Run page)
                tops.insert(item.top());
            }
            return int(tops.size());
        };
        QCOMPARE(rows(900), 1);
        QVERIFY(rows(360) > 1);
        QVERIFY(rows(200) > rows(360));
    }

    void skipRedoAndPauseBehave() {
        const QString folder = makeProject("skip");
        auto window = openWindow(folder);
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        CollectionRunPage* run = startThreeTrialCampaign(*window, *wizard, "line", false);
        QVERIFY(run);

        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        click(child<QPushButton>(wizard, "collectionPause")); // takes effect after this trial
        click(child<QPushButton>(wizard, "collectionConfirm"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Paused, 5000);
        QCOMPARE(child<QPushButton>(wizard, "collectionPause")->text(), QStringLiteral("Resume"));
        // Skip while paused: t0002 is skipped without running.
        click(child<QPushButton>(wizard, "collectionSkip"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Paused && run->statusText().contains(QStringLiteral("t0003")), 5000);
        click(child<QPushButton>(wizard, "collectionPause")); // Resume
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        click(child<QPushButton>(wizard, "collectionConfirm"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);

        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "line";
        const std::string first = readAll(dataset / "trials" / "t0001_assembly.csv");
        // Redo the last (t0003): it runs again under its id; the operator says failure this time.
        click(child<QPushButton>(wizard, "collectionRedo"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        QVERIFY(child<QLabel>(wizard, "collectionTarget")->text().contains(QStringLiteral("t0003")));
        click(child<QRadioButton>(wizard, "collectionOutcomeFailure"));
        click(child<QPushButton>(wizard, "collectionConfirm"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);

        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), size_t(2));
        QVERIFY(d.findTrial("t0001"));
        QVERIFY(!d.findTrial("t0002"));
        QCOMPARE(*d.findTrial("t0003")->outcome, std::string("failure"));
        QCOMPARE(readAll(dataset / "trials" / "t0001_assembly.csv"), first);
        QCOMPARE(snapid::cell::loadSkippedTrials(dataset), std::set<std::string>{"t0002"});
        wizard->close();
    }

    void eachTrialIsInTheBrowserAsSoonAsItIsRecorded() {
        const QString folder = makeProject("live");
        auto window = openWindow(folder);
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        CollectionRunPage* run = startThreeTrialCampaign(*window, *wizard, "live", false);
        QVERIFY(run);
        auto* browser = window->dock(QStringLiteral("trialBrowser"))->findChild<snapid::widgets::TrialBrowserWidget*>();
        QVERIFY(browser);
        QCOMPARE(browser->tableModel()->rowCount(), 0);
        for (int k = 1; k <= 2; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            if (k == 2) click(child<QPushButton>(wizard, "collectionPause")); // after this trial
            click(child<QPushButton>(wizard, "collectionConfirm"));
            // Listed as soon as it is written, while the campaign goes on (before Finish).
            QTRY_COMPARE_WITH_TIMEOUT(browser->tableModel()->rowCount(), k, 5000);
            QCOMPARE(window->dataset()->trials.back().id, std::string(k == 1 ? "t0001" : "t0002"));
            QVERIFY(run->state() != State::Finished);
        }
        QCOMPARE(window->project()->activeDataset(), std::string("live"));
        // Redo last takes t0002 out of the browser too.
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Paused, 5000);
        click(child<QPushButton>(wizard, "collectionRedo"));
        QTRY_COMPARE_WITH_TIMEOUT(browser->tableModel()->rowCount(), 1, 5000);
        QCOMPARE(window->dataset()->trials.size(), size_t(1));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Paused, 5000);
        click(child<QPushButton>(wizard, "collectionPause")); // Resume: t0002 and t0003
        for (int k = 2; k <= 3; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            click(child<QPushButton>(wizard, "collectionConfirm"));
            QTRY_COMPARE_WITH_TIMEOUT(browser->tableModel()->rowCount(), k, 5000);
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
        // Finish with the box unticked: the dataset active before the campaign (none) is back.
        click(wizard->button(QWizard::NextButton));
        click(child<QCheckBox>(wizard, "collectionMakeActive"));
        click(wizard->button(QWizard::FinishButton));
        QCOMPARE(window->project()->activeDataset(), std::string());
        QVERIFY(!window->dataset());
        QCOMPARE(browser->tableModel()->rowCount(), 0);
        QCOMPARE(snapid::loadDataset(fs::path(folder.toStdString()) / "datasets" / "live").trials.size(), size_t(3));
    }

    void interruptedCampaignIsOfferedForResumeAndCompletes() {
        const QString folder = makeProject("resume");
        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "again";
        std::string firstTrial;
        {
            auto window = openWindow(folder);
            CollectionWizard* wizard = openWizard(*window);
            QVERIFY(wizard);
            CollectionRunPage* run = startThreeTrialCampaign(*window, *wizard, "again", false);
            QVERIFY(run);
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            click(child<QPushButton>(wizard, "collectionConfirm"));
            // The next trial is under way (or already waiting for its confirmation): not recorded.
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Running || run->state() == State::WaitingForOutcome, 5000);
            firstTrial = readAll(dataset / "trials" / "t0001_assembly.csv");
            // The window goes away mid-trial (as a crash or a closed Studio would).
        }
        QCOMPARE(snapid::loadDataset(dataset).trials.size(), size_t(1));

        // Reopening the project offers the campaign; Yes opens the wizard at the Run page.
        dialogs().setAnswer(QMessageBox::Yes);
        auto window = openWindow(folder);
        QVERIFY(dialogs().waitForDialog(10000));
        QVERIFY(dialogs().seen().first().text.contains(QStringLiteral("1 of 3")));
        CollectionWizard* wizard = snapid::test::findCollectionWizard(*window);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(CollectionWizard::RunPageId));
        auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
        for (int k = 0; k < 2; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            click(child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), size_t(3));
        std::set<std::string> ids;
        for (const auto& t : d.trials) ids.insert(t.id);
        QCOMPARE(ids, (std::set<std::string>{"t0001", "t0002", "t0003"}));
        QCOMPARE(readAll(dataset / "trials" / "t0001_assembly.csv"), firstTrial);
        wizard->close();

        // A finished campaign is not offered again.
        dialogs().clear();
        window.reset();
        window = openWindow(folder);
        QTest::qWait(500); // the scan is off the GUI thread; nothing must come of it
        QVERIFY(dialogs().seen().isEmpty());
    }

    void cancelMidCampaignAsksLogsAndOffersTheResume() {
        const QString folder = makeProject("cancel");
        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "halfway";
        auto window = openWindow(folder);
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        CollectionRunPage* run = startThreeTrialCampaign(*window, *wizard, "halfway", false);
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        click(child<QPushButton>(wizard, "collectionConfirm"));
        QTRY_VERIFY_WITH_TIMEOUT(snapid::loadDataset(dataset).trials.size() == 1, 10000);

        // Cancel asks first; "Go on collecting" (No) keeps the wizard and the campaign going.
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
        click(wizard->button(QWizard::CancelButton));
        QVERIFY(dialogs().waitForDialog());
        QCOMPARE(dialogs().seen().front().title, QStringLiteral("Stop collecting?"));
        QVERIFY2(dialogs().seen().front().text.contains(QStringLiteral("1 of 3")), qPrintable(dialogs().seen().front().text));
        QTest::qWait(100);
        QVERIFY(wizard->isVisible());

        // Yes stops: the wizard closes, the log says so, the recorded trial stays.
        QPointer<CollectionWizard> closing(wizard);
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        click(wizard->button(QWizard::CancelButton));
        QVERIFY(dialogs().waitForDialog());
        QTRY_VERIFY_WITH_TIMEOUT(!closing || !closing->isVisible(), 10000);
        QTRY_VERIFY(std::any_of(window->messageLog().entries().begin(), window->messageLog().entries().end(),
                                [](const auto& e) { return e.text.contains(QStringLiteral("stopped by the user with")); }));
        QVERIFY(snapid::loadDataset(dataset).trials.size() >= 1);

        // Collect Data… offers the stopped campaign; Yes resumes it at the Run page.
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        QTRY_VERIFY(!snapid::test::findCollectionWizard(*window, 0));
        window->findChild<QAction*>(QStringLiteral("collectDataAction"))->trigger();
        QVERIFY(dialogs().waitForDialog(10000));
        QCOMPARE(dialogs().seen().front().title, QStringLiteral("Resume the campaign?"));
        CollectionWizard* resumed = snapid::test::findCollectionWizard(*window);
        QVERIFY(resumed);
        QCOMPARE(resumed->currentId(), int(CollectionWizard::RunPageId));
        QPointer<CollectionWizard> again(resumed);
        dialogs().setAnswer(QMessageBox::Yes);
        resumed->reject(); // asks again (the campaign still has trials to run), Yes closes it
        QTRY_VERIFY_WITH_TIMEOUT(!again || !again->isVisible(), 10000);
    }

    void virtualPartResetPromptWaitsForTheOperator() {
        const QString folder = makeProject("reset");
        auto window = openWindow(folder);
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        CollectionRunPage* run = startThreeTrialCampaign(*window, *wizard, "manual", true);
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForReset, 5000);
        QVERIFY(child<QWidget>(wizard, "collectionPrompt")->isVisible());
        QVERIFY(!window->cellSession().isBusy());
        click(child<QPushButton>(wizard, "collectionPromptYes"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        click(child<QPushButton>(wizard, "collectionAbort"));
        QTRY_VERIFY(run->state() == State::Aborted);
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled());
        wizard->close();
    }

    void operatorPartSupplyPromptsWhileTheWorkerWaits() {
        // A real cell's part supply (CellConnection's OperatorPartSupply calls these on the worker).
        // The emulated cell supplies its own parts, so the worker side runs as a session job here.
        const QString folder = makeProject("supply");
        auto window = openWindow(folder);
        OperatorPartSupply* supply = snapid::studio::collectionPartSupply(*window);
        QVERIFY(supply);
        CellSession& session = window->cellSession();
        QSignalSpy finished(&session, &CellSession::jobFinished);
        std::atomic<bool> seated{false};
        QVERIFY(session.runJob(QStringLiteral("test: part supply"), [&](const snapid::cell::CellDevices&, const std::atomic<bool>& cancel) {
            supply->setJobCancelFlag(&cancel);
            supply->askForNewPart(1);
            seated = supply->askPartSeated();
            supply->setJobCancelFlag(nullptr);
        }));
        // Outside the wizard the question is a non-modal box; the worker waits for it.
        QMessageBox* box = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT((box = window->findChild<QMessageBox*>(QStringLiteral("partSupplyPrompt"))) != nullptr, 5000);
        QVERIFY(box->text().contains(QStringLiteral("new male part")));
        QVERIFY(session.isBusy());
        QVERIFY(finished.isEmpty());
        click(box->findChild<QAbstractButton*>(QStringLiteral("partSupplyYes")));
        QTRY_VERIFY_WITH_TIMEOUT((box = window->findChild<QMessageBox*>(QStringLiteral("partSupplyPrompt"))) != nullptr &&
                                     box->text().contains(QStringLiteral("seated")), 5000);
        click(box->findChild<QAbstractButton*>(QStringLiteral("partSupplyYes")));
        QVERIFY(finished.wait(5000));
        QCOMPARE(finished.first().at(2).toString(), QString());
        QVERIFY(seated);

        // Stop (Esc) ends the worker's wait as a stopped job.
        finished.clear();
        QVERIFY(session.runJob(QStringLiteral("test: part supply"), [&](const snapid::cell::CellDevices&, const std::atomic<bool>& cancel) {
            supply->setJobCancelFlag(&cancel);
            struct Clear {
                OperatorPartSupply* s;
                ~Clear() { s->setJobCancelFlag(nullptr); }
            } clear{supply};
            supply->askForNewPart(2);
        }));
        QTRY_VERIFY_WITH_TIMEOUT(supply->isAsking(), 5000);
        window->stopAction()->trigger();
        QVERIFY(finished.wait(5000));
        QCOMPARE(finished.first().at(1).toBool(), true);
        QTRY_VERIFY(!supply->isAsking());
    }

    void campaignOnTheEmulatedCell() {
        // The drivers' emulators: the emulated UR3 + FT300 in-process, opened from a description.
        snapid::test::EmulatedCellThread emulator;
        QVERIFY2(emulator.error().isEmpty(), qPrintable(emulator.error()));
        const QString description = emulator.writeDescription(_dir.path());
        const QString folder = makeProject("emulated");
        snapid::studio::StudioOptions options;
        options.projectFolder = folder;
        options.cell = description;
        MainWindow window(options);
        window.setInteractive(false);
        window.show();
        QVERIFY(window.openProject(folder));
        CellSession& cell = window.cellSession();
        QCOMPARE(cell.kind(), CellSession::Kind::Ur3);
        QTRY_VERIFY_WITH_TIMEOUT(!cell.isConnecting(), 10000);
        QVERIFY2(cell.lastError().isEmpty(), qPrintable(cell.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(cell.robotConnected() && cell.sensorConnected(), 5000);

        CollectionWizard* wizard = openWizard(window);
        QVERIFY(wizard);
        CollectionRunPage* run = startThreeTrialCampaign(window, *wizard, "emulated", false);
        QVERIFY(run);
        // Each trial runs through RTDE and the URCap stream; the outcome is suggested from the
        // force profile (a real cell's rule) and confirmed.
        for (int k = 0; k < 3; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 30000);
            click(child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "emulated";
        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), size_t(3));
        std::set<double> dx;
        for (const auto& t : d.trials) {
            QVERIFY(t.hasPhase(snapid::Phase::Assembly));
            QVERIFY(t.state.has_value());
            QVERIFY2(fs::exists(dataset / snapid::trialSnapshotFile(t.id)), t.id.c_str());
            dx.insert(t.offset->dx_mm);
        }
        QCOMPARE(dx, (std::set<double>{-1.0, 0.0, 1.0}));
    }

private:
    QString makeProject(const QString& name) {
        const QString folder = _dir.filePath(name);
        snapid::project::Project::create(folder.toStdString(), name.toStdString());
        return folder;
    }

    static Eigen::Vector3d tcp(MainWindow& window) { return snapid::test::virtualTcp_mm(window); }
    static CollectionWizard* openWizard(MainWindow& window) { return snapid::test::openCollectionWizard(window); }

    /// Plan dx in {-1, 0, 1} (dθz 0) in plan order, no probing; through the cell check.
    static CollectionRunPage* startThreeTrialCampaign(MainWindow& window, CollectionWizard& wizard, const char* dataset,
                                                      bool manualReset) {
        (void)window;
        snapid::test::setLinePlan(wizard, dataset, 1.0, manualReset);
        return snapid::test::passCellCheck(wizard);
    }

    QTemporaryDir _dir;
};

QTEST_MAIN(TestStudioCollection)
#include "tst_studio_collection.moc"
