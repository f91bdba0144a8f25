// SPDX-License-Identifier: Apache-2.0
// The collection wizard continues the active dataset's campaign (issue 16), as `snapid collect
// --append` does: a campaign of 50 trials (written by the core's runCampaign, as the CLI does)
// gains 25 trials through the wizard on the virtual cell, their ids t0051..t0075 after its own,
// nothing recorded changes, the plan-size warning counts the campaign's trials, the trial browser
// lists all 75 and Retrain trains on them; a plan with another procedure or a dataset without a
// campaign is refused with the reason; "Suggest more" chooses to continue a campaign's dataset
// (in English and Japanese) and, when the active dataset becomes one without a campaign while the
// wizard is open, goes back to a new dataset with the reason shown; an appended campaign stopped
// early resumes its new trials.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include "CoreMessageText.h"
#include "StudioTranslations.h"

#include "workflows/collection/CollectionPlanPage.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/retrain/RetrainReportPanel.h"
#include "workflows/retrain/RetrainWorkflow.h"

#include "ViewDock.h"
#include "cell/Campaign.h"
#include "cell/GuidedCampaign.h"
#include "cell/OffsetPlan.h"
#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialTableModel.h"

#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include <filesystem>
#include <set>

using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::test::child;
using snapid::test::click;
using snapid::test::readAll;
using State = snapid::studio::CollectionRunPage::State;
namespace fs = std::filesystem;

namespace {

constexpr int kStoredTrials = 50; // the 5 x 5 grid twice
constexpr int kAddedTrials = 25;  // the 5 x 5 grid once more

/// The 5 x 5 grid at 1 mm / 1 deg without probing, in plan order.
snapid::cell::CampaignSettings gridSettings(const snapid::studio::CellSession& session, int repeats) {
    snapid::cell::CampaignSettings s;
    s.name = "stored";
    s.patterns = snapid::cell::gridOffsets({2.0, 2.0, 1.0, 1.0});
    s.repeats = repeats;
    s.shuffle = false;
    s.procedure = session.description().procedure;
    s.procedure.probing = false;
    return s;
}

std::set<std::string> idsOf(const snapid::Dataset& dataset) {
    std::set<std::string> ids;
    for (const auto& t : dataset.trials) ids.insert(t.id);
    return ids;
}

std::set<std::string> idRange(int first, int last) {
    std::set<std::string> ids;
    for (int k = first; k <= last; ++k) ids.insert(QStringLiteral("t%1").arg(k, 4, 10, QLatin1Char('0')).toStdString());
    return ids;
}

} // namespace

class TestStudioCollectionAppend : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_collection_append"));
        QVERIFY(_dir.isValid());
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    void continuingAddsTrialsThatTheBrowserAndRetrainSee() {
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("append"));
        const fs::path dataset = storeCampaign(folder);
        const std::string firstCsv = readAll(dataset / "trials" / "t0001_assembly.csv");
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        QTRY_VERIFY(window->dataset() && window->dataset()->trials.size() == std::size_t(kStoredTrials));
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);

        // A new dataset with the 5 x 5 grid once is small; continuing the 50 trials is not.
        setGridPlan(*wizard);
        auto* warning = child<QLabel>(wizard, "collectionPlanSizeWarning");
        QVERIFY(warning->isVisibleTo(wizard));
        child<QRadioButton>(wizard, "collectionContinueDataset")->click();
        QCOMPARE(child<QLineEdit>(wizard, "collectionDatasetName")->text(), QStringLiteral("stored"));
        QVERIFY(!child<QLineEdit>(wizard, "collectionDatasetName")->isEnabled());
        QVERIFY2(child<QLabel>(wizard, "collectionContinueNote")->text().contains(QStringLiteral("after its 50 trial(s)")),
                 qPrintable(child<QLabel>(wizard, "collectionContinueNote")->text()));
        QVERIFY2(!warning->isVisibleTo(wizard), qPrintable(warning->text()));

        CollectionRunPage* run = snapid::test::passCellCheck(*wizard);
        QVERIFY(run);
        for (int k = 0; k < kAddedTrials; ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            click(child<QPushButton>(wizard, "collectionConfirm"));
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);
        QVERIFY(child<QLabel>(wizard, "collectionProgressText")->text().startsWith(QStringLiteral("75 of 75")));
        click(wizard->button(QWizard::NextButton));
        click(wizard->button(QWizard::FinishButton));

        // On disk: the campaign's 50 trials as they were, the 25 new ones after them.
        const snapid::Dataset d = snapid::loadDataset(dataset);
        QCOMPARE(d.trials.size(), std::size_t(kStoredTrials + kAddedTrials));
        QCOMPARE(idsOf(d), idRange(1, kStoredTrials + kAddedTrials));
        QCOMPARE(readAll(dataset / "trials" / "t0001_assembly.csv"), firstCsv);
        QCOMPARE(snapid::cell::loadCampaignPlan(dataset).trials.size(), std::size_t(kStoredTrials + kAddedTrials));
        QVERIFY(!snapid::cell::GuidedCampaign::hasTrialsToRun(dataset));

        // The window's dataset and the trial browser hold all of them.
        QTRY_VERIFY(window->dataset() && window->dataset()->trials.size() == std::size_t(kStoredTrials + kAddedTrials));
        auto* browser = window->dock(QStringLiteral("trialBrowser"))->findChild<snapid::widgets::TrialBrowserWidget*>();
        QVERIFY(browser);
        QCOMPARE(browser->tableModel()->rowCount(), kStoredTrials + kAddedTrials);

        // Retrain & Deploy trains on the 75 trials.
        auto* retrain = window->findChild<snapid::studio::RetrainWorkflow*>(QStringLiteral("retrainWorkflow"));
        QVERIFY(retrain);
        QSignalSpy finished(retrain, &snapid::studio::RetrainWorkflow::runFinished);
        QAction* action = window->findChild<QAction*>(QStringLiteral("retrainDeployAction"));
        QVERIFY(action && action->isEnabled());
        action->trigger();
        QVERIFY(finished.wait(120000));
        const QString outcome = finished.front().at(0).toString();
        QVERIFY2(outcome == QLatin1String("deployed") || outcome == QLatin1String("kept"), qPrintable(outcome));
        const QString report = retrain->reportPanel()->reportText();
        QVERIFY2(report.contains(QStringLiteral("Trained on 'stored' (75 trial(s))")), qPrintable(report.left(400)));
    }

    void aMismatchOrADatasetWithoutCampaignIsRefused() {
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("mismatch"));
        const fs::path dataset = storeCampaign(folder);
        const std::string planBefore = readAll(snapid::cell::campaignPlanFile(dataset));
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);

        // Probing on: another trial procedure than the campaign's.
        setGridPlan(*wizard);
        child<QCheckBox>(wizard, "collectionProbing")->setChecked(true);
        child<QRadioButton>(wizard, "collectionContinueDataset")->click();
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::PlanPageId));
        const QString summary = child<QLabel>(wizard, "collectionPlanSummary")->text();
        QVERIFY2(summary.contains(QStringLiteral("Cannot continue the dataset 'stored'")) &&
                     summary.contains(QStringLiteral("procedure: the new plan's differs from the campaign's")),
                 qPrintable(summary));
        QCOMPARE(readAll(snapid::cell::campaignPlanFile(dataset)), planBefore);

        // Back to the campaign's procedure: accepted.
        child<QCheckBox>(wizard, "collectionProbing")->setChecked(false);
        click(wizard->button(QWizard::NextButton));
        QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));
        wizard->back();
        wizard->reject();
        QTRY_VERIFY(!window->findChild<CollectionWizard*>(QStringLiteral("collectionWizard")));
        QCOMPARE(readAll(snapid::cell::campaignPlanFile(dataset)), planBefore); // nothing written before the start

        // A dataset that no campaign wrote cannot be continued: the reason, and no Next.
        snapid::Dataset plain = snapid::loadDataset(dataset);
        window->project()->saveDataset(plain, "plain");
        window->project()->setActiveDataset("plain");
        QVERIFY(window->saveProject() && window->reloadDataset());
        wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        setGridPlan(*wizard);
        auto* continueDataset = child<QRadioButton>(wizard, "collectionContinueDataset");
        QVERIFY(!continueDataset->isEnabled());
        continueDataset->click(); // disabled: nothing happens
        QVERIFY(child<QRadioButton>(wizard, "collectionNewDataset")->isChecked());
        const auto* note = child<QLabel>(wizard, "collectionContinueNote");
        QVERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QStringLiteral("'plain' cannot be continued")) &&
                     note->text().contains(QStringLiteral("holds no campaign.json to append to")),
                 qPrintable(note->text()));
        QCOMPARE(continueDataset->toolTip(), note->text());
        // A new dataset is still possible.
        QVERIFY(child<QLineEdit>(wizard, "collectionDatasetName")->isEnabled());
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled());
    }

    void suggestMoreChoosesToContinueTheActiveDataset_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("ja") << QStringLiteral("ja");
    }

    /// A campaign's dataset: Suggest more continues it. The active dataset becoming one without a
    /// campaign while the wizard is open: the choice goes back to a new dataset, with why.
    void suggestMoreChoosesToContinueTheActiveDataset() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        if (language != QLatin1String("en")) QVERIFY(!translations.install(QLocale(language)).isEmpty());
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("suggest-") + language);
        const fs::path stored = storeCampaign(folder);
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        auto* newDataset = child<QRadioButton>(wizard, "collectionNewDataset");
        auto* continueDataset = child<QRadioButton>(wizard, "collectionContinueDataset");
        auto* name = child<QLineEdit>(wizard, "collectionDatasetName");
        auto* note = child<QLabel>(wizard, "collectionContinueNote");
        QVERIFY(newDataset->isChecked());
        QVERIFY(continueDataset->isEnabled());
        auto* source = child<QComboBox>(wizard, "collectionPlanSource");
        source->setCurrentIndex(source->findData(snapid::studio::CollectionPlanPage::Suggest));
        QVERIFY(continueDataset->isChecked());
        QCOMPARE(name->text(), QStringLiteral("stored"));
        QVERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QStringLiteral("stored")) && note->text().contains(QString::number(kStoredTrials)),
                 qPrintable(note->text()));
        // The user may still choose a new dataset for the suggestions.
        newDataset->click();
        QVERIFY(name->isEnabled());
        QVERIFY(name->text() != QStringLiteral("stored"));
        continueDataset->click();
        QVERIFY(continueDataset->isChecked());

        // The window's active dataset becomes one no campaign wrote: not offered to continue.
        window->project()->saveDataset(snapid::loadDataset(stored), "plain");
        window->project()->setActiveDataset("plain");
        QVERIFY(window->saveProject() && window->reloadDataset());
        QVERIFY(newDataset->isChecked());
        QVERIFY(!continueDataset->isEnabled());
        QVERIFY(name->isEnabled());
        QVERIFY(name->text() != QStringLiteral("plain"));
        const QString reason = snapid::studio::coreMessageText(
            window->project()->datasetFolder("plain").string() + ": holds no campaign.json to append to");
        QVERIFY(note->isVisible());
        QVERIFY2(note->text().contains(QStringLiteral("plain")) && note->text().contains(reason), qPrintable(note->text()));
        QVERIFY2(continueDataset->toolTip().contains(reason), qPrintable(continueDataset->toolTip()));
        if (language != QLatin1String("en")) QVERIFY2(!reason.contains(QLatin1String("holds no")), qPrintable(reason));

        // And back to the campaign's dataset: offered again (the user chooses).
        window->project()->setActiveDataset("stored");
        QVERIFY(window->saveProject() && window->reloadDataset());
        QVERIFY(continueDataset->isEnabled());
        QVERIFY(newDataset->isChecked());
    }

    void anAppendedCampaignStoppedEarlyResumesItsNewTrials() {
        const QString folder = snapid::test::makeCollectionProject(_dir, QStringLiteral("resume"));
        const fs::path dataset = storeCampaign(folder);
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        setGridPlan(*wizard);
        child<QRadioButton>(wizard, "collectionContinueDataset")->click();
        CollectionRunPage* run = snapid::test::passCellCheck(*wizard);
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        click(child<QPushButton>(wizard, "collectionConfirm"));
        // The second added trial awaits its outcome: Abort drops it.
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
        QCOMPARE(snapid::loadDataset(dataset).trials.size(), std::size_t(kStoredTrials + 1));
        click(child<QPushButton>(wizard, "collectionAbort"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Aborted, 15000);
        window.reset(); // the Studio ends with the campaign unfinished

        // The joined plan is the campaign's: a resume (the Studio's or `snapid collect --resume`)
        // runs the added trials, from t0052.
        QVERIFY(snapid::cell::GuidedCampaign::hasTrialsToRun(dataset));
        const auto resumed = snapid::cell::GuidedCampaign::resume(dataset);
        QCOMPARE(resumed->status().total, kStoredTrials + kAddedTrials);
        QCOMPARE(resumed->status().committed, kStoredTrials + 1);
        QCOMPARE(resumed->nextTrial()->id, std::string("t0052"));
    }

private:
    /// The project's active dataset "stored": a 50-trial campaign run by the core as
    /// `snapid simulate` runs it, with the procedure of the window's virtual cell.
    fs::path storeCampaign(const QString& projectFolder) {
        auto project = snapid::project::Project::open(projectFolder.toStdString());
        const fs::path dataset = project.datasetFolder("stored");
        snapid::studio::CellSession session; // its description: the virtual cell's
        const snapid::cell::CampaignPlan plan =
            snapid::cell::makeCampaignPlan(gridSettings(session, 2), session.description().part);
        snapid::cell::VirtualCell cell(session.description().part);
        snapid::cell::runCampaign(cell.devices(), dataset, plan);
        project.setActiveDataset("stored");
        project.save();
        return dataset;
    }

    /// On the Plan page: the 5 x 5 grid once, no probing, in plan order, order seed 2.
    static void setGridPlan(CollectionWizard& wizard) {
        child<QDoubleSpinBox>(&wizard, "gridRangeX")->setValue(2.0);
        child<QDoubleSpinBox>(&wizard, "gridStepX")->setValue(1.0);
        child<QDoubleSpinBox>(&wizard, "gridRangeTheta")->setValue(2.0);
        child<QDoubleSpinBox>(&wizard, "gridStepTheta")->setValue(1.0);
        child<QSpinBox>(&wizard, "collectionRepeats")->setValue(1);
        child<QSpinBox>(&wizard, "collectionSeed")->setValue(2);
        child<QCheckBox>(&wizard, "collectionShuffle")->setChecked(false);
        child<QCheckBox>(&wizard, "collectionProbing")->setChecked(false);
        child<QCheckBox>(&wizard, "collectionAutoReset")->setChecked(true);
    }


    QTemporaryDir _dir;
};

QTEST_MAIN(TestStudioCollectionAppend)
#include "tst_studio_collection_append.moc"
