// SPDX-License-Identifier: Apache-2.0
// The retrain-and-deploy workflow driven as a user would: the training settings kept in the
// project, Retrain & Deploy giving version 1 then 2, rollback, a gate that fails (the user keeps
// the current model), cancel, the tree editor's edited model, and a deploy during a running trial.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "ViewDock.h"
#include "workflows/retrain/ModelRegistryPanel.h"
#include "workflows/retrain/CalibrationReport.h"
#include "workflows/retrain/RetrainReport.h"
#include "workflows/retrain/RetrainReportPanel.h"
#include "project/ProjectSettings.h"
#include "workflows/retrain/RetrainWorkflow.h"
#include "workflows/retrain/TrainingSettingsPanel.h"

#include "project/ModelRegistry.h"
#include "project/Project.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "method/AllocatorTuning.h"
#include "method/ModelFormat.h"

#include "treeeditor/TreeEditorWidget.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QDockWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include <algorithm>
#include <memory>

using snapid::project::ModelRegistry;
using snapid::project::Project;
using snapid::studio::MainWindow;
using snapid::studio::ModelRegistryPanel;
using snapid::studio::RetrainWorkflow;
using snapid::studio::TrainingSettingsPanel;

namespace {

constexpr int kTrainingTimeout_ms = 30000;

// The paper's 9 x 9 grid (81 trials) to train on and its validation patterns (17) to validate on:
// about a second to simulate, well under one to train.
const snapid::Dataset& gridDataset() {
    static const snapid::Dataset dataset = snapid::cell::simulatePlan(snapid::cell::paperTrainingPlan(0), "grid");
    return dataset;
}
const snapid::Dataset& validationDataset() {
    static const snapid::Dataset dataset =
        snapid::cell::simulatePlan(snapid::cell::paperValidationPlan(1), "validation");
    return dataset;
}

bool sameModel(const snapid::Model* a, const snapid::Model& b) {
    return a && snapid::modelToJson(*a) == snapid::modelToJson(b);
}

} // namespace

class TestStudioRetrain : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_retrain"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_projects.isValid());
        (void)gridDataset();
        (void)validationDataset();
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::NoButton);
    }

    void settingsAreStoredInTheProjectAndRestored() {
        const QString folder = makeProject(QStringLiteral("settings"));
        {
            auto window = openWindow(folder);
            RetrainWorkflow* workflow = workflowOf(*window);
            QVERIFY(workflow);
            QVERIFY(window->findChild<QDockWidget*>(QStringLiteral("trainingSettings")));
            auto* tSpan = window->findChild<QDoubleSpinBox*>(QStringLiteral("tSpanSpin"));
            auto* gate = window->findChild<QDoubleSpinBox*>(QStringLiteral("gateMinSuccessSpin"));
            QVERIFY(tSpan && gate);
            QCOMPARE(tSpan->value(), 2.0); // the default
            tSpan->setValue(1.5);
            gate->setValue(90.0);
            const Project reread = Project::open(folder.toStdString());
            QCOMPARE(reread.settings()["training"]["t_span_s"].get<double>(), 1.5);
            QCOMPARE(reread.settings()["acceptance_gate"]["min_validation_success"].get<double>(), 0.9);
            QCOMPARE(reread.settings()["validation_dataset"].get<std::string>(), std::string("valid"));
        }
        auto window = openWindow(folder);
        QCOMPARE(window->findChild<QDoubleSpinBox*>(QStringLiteral("tSpanSpin"))->value(), 1.5);
        QCOMPARE(window->findChild<QDoubleSpinBox*>(QStringLiteral("gateMinSuccessSpin"))->value(), 90.0);
        QCOMPARE(workflowOf(*window)->settings().validationDataset, std::string("valid"));
    }

    void settingsJsonRoundTripsAndNamesBadFields() {
        snapid::project::ProjectSettings settings;
        settings.training.tSpanSeconds = 1.25;
        settings.training.probeTSpanSeconds = 0.8;
        settings.training.fpca.components = 3;
        settings.training.scope = snapid::FpcaScope::Global;
        settings.training.svm.C = 4.0;
        settings.gate.minValidationSuccess = 0.97;
        settings.validationDataset = "valid";
        nlohmann::json projectSettings = {{"other", 1}};
        snapid::project::storeProjectSettings(projectSettings, settings);
        std::vector<std::string> problems;
        const auto back = snapid::project::loadProjectSettings(projectSettings, &problems);
        QVERIFY(problems.empty());
        QCOMPARE(snapid::trainingSettingsJson(back.training),
                 snapid::trainingSettingsJson(settings.training));
        QCOMPARE(back.gate.minValidationSuccess, 0.97);
        QCOMPARE(back.validationDataset, std::string("valid"));
        QCOMPARE(projectSettings["other"].get<int>(), 1);

        projectSettings["training"]["folds"] = "five";
        const auto lenient = snapid::project::loadProjectSettings(projectSettings, &problems);
        QCOMPARE(lenient.training.folds, snapid::TrainingSettings{}.folds);
        QCOMPARE(problems.size(), std::size_t(1));
        QVERIFY2(QString::fromStdString(problems.front()).contains(QStringLiteral("training.folds")),
                 problems.front().c_str());
    }

    // The window's excluded trials (through the workflow's context) never reach training.
    void excludedTrialsAreLeftOutOfTraining() {
        const QString folder = makeProject(QStringLiteral("excluded"));
        auto window = openWindow(folder);
        QStringList excluded;
        for (size_t i = 0; i < gridDataset().trials.size(); i += 9)
            excluded << QString::fromStdString(gridDataset().trials[i].id);
        window->excludeTrials(excluded);
        QCOMPARE(window->excludedTrials().ids().size(), excluded.size());

        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        QVERIFY(window->model());
        QCOMPARE(window->model()->metadata.trialCount, int(gridDataset().trials.size()) - int(excluded.size()));
        QVERIFY(window->model()->metadata.datasetDigest != snapid::datasetDigest(gridDataset()));
    }

    void retrainDeploysVersionsAndRollbackRestores() {
        const QString folder = makeProject(QStringLiteral("versions"));
        auto window = openWindow(folder);
        RetrainWorkflow* workflow = workflowOf(*window);
        auto* action = window->findChild<QAction*>(QStringLiteral("retrainDeployAction"));
        QVERIFY(action && action->isEnabled());
        QVERIFY(!window->model());

        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        const ModelRegistry registry(*window->project());
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
        QVERIFY(sameModel(window->model(), registry.load(1)));
        const auto entry1 = registry.entry(1);
        QCOMPARE(entry1.source, std::string("trained"));
        QCOMPARE(entry1.report["gate"]["passed"].get<bool>(), true);
        QVERIFY(entry1.report["method"].get<std::string>().find("valid") != std::string::npos);
        QVERIFY(workflow->lastCheck() && workflow->lastCheck()->passed);
        const QString report = workflow->reportPanel()->reportText();
        QVERIFY2(report.contains(QStringLiteral("Table 2")) && report.contains(QStringLiteral("Confusion matrix")),
                 qPrintable(report.left(300)));
        // The self-calibration section: the chosen rule and a reliability plot of a calibrated model.
        QVERIFY(report.contains(QStringLiteral("Self-calibration")));
        const auto& choice = window->model()->phase(snapid::Phase::Assembly)->identification;
        // The search's choice per tree and its nested held-out estimate (the default search is per tree).
        int searched = 0;
        for (const snapid::PhaseModel& pm : window->model()->phases) {
            if (!pm.search || !pm.search->treeSetting || pm.search->foldSuccess.empty()) continue;
            ++searched;
            const snapid::ClassifierSetting& c = *pm.search->treeSetting;
            const QString line = QStringLiteral("%1: per tree: p %2, C %3, gamma %4; held-out success %5 ± %6 over %7 nested folds")
                                     .arg(QString::fromStdString(std::string(snapid::phaseKey(pm.phase))))
                                     .arg(c.components).arg(c.C).arg(c.gamma)
                                     .arg(snapid::studio::percentText(pm.search->success))
                                     .arg(100 * pm.search->spread, 0, 'f', 1)
                                     .arg(pm.search->foldSuccess.size());
            QVERIFY2(report.contains(line), qPrintable(line));
        }
        QVERIFY(searched > 0);
        // The walk, as `snapid train` and `inspect` print it: the default, then the others.
        const QString hybridWalk = QStringLiteral("walk: by sign where a node's held-out decisions separate it, else by probability");
        QCOMPARE(window->model()->settings.walk, snapid::NodeWalk::SignElseProbability);
        QVERIFY2(report.contains(QStringLiteral("nested folds; ") + hybridWalk), qPrintable(hybridWalk));
        snapid::Model walked = *window->model();
        for (snapid::NodeWalk walk : {snapid::NodeWalk::Probability, snapid::NodeWalk::Sign}) {
            for (snapid::PhaseModel& pm : walked.phases)
                if (pm.search) pm.search->walk = walk;
            const QString html = snapid::studio::calibrationReportHtml(walked);
            QCOMPARE(html.contains(QStringLiteral("walk: by probability (each node's side of P = 0.5)")),
                     walk == snapid::NodeWalk::Probability);
            QVERIFY(!html.contains(hybridWalk));
            QCOMPARE(html.contains(QStringLiteral("walk:")), walk != snapid::NodeWalk::Sign); // the paper's goes unsaid
        }
        if (choice && choice->applies()) {
            QVERIFY(report.contains(QStringLiteral("Chosen rule:")));
            const QImage plot = snapid::studio::reliabilityPlot(*window->model());
            QVERIFY(!plot.isNull());
            int coloured = 0; // the trees' curves: the axes and labels are black and grey
            for (int y = 0; y < plot.height(); ++y)
                for (int x = 0; x < plot.width(); ++x) coloured += plot.pixelColor(x, y).saturation() > 120;
            QVERIFY2(coloured > 200, qPrintable(QString::number(coloured)));
        }
        auto* editor = window->dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor && editor->hasModel());
        QVERIFY(snapid::modelToJson(editor->model()) == snapid::modelToJson(registry.load(1)));

        // A second run with other settings: version 2, and the report holds the diff against 1.
        window->findChild<QDoubleSpinBox*>(QStringLiteral("tSpanSpin"))->setValue(1.5);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        QCOMPARE(registry.activeVersion(), std::optional<int>(2));
        QVERIFY(sameModel(window->model(), registry.load(2)));
        QCOMPARE(registry.entry(2).settings["t_span_s"].get<double>(), 1.5);
        QVERIFY(workflow->reportPanel()->reportText().contains(QStringLiteral("Changes against the deployed model")));
        QVERIFY(!workflow->reportPanel()->reportText().contains(QStringLiteral("No model is deployed yet")));

        // The registry dock lists both, the newest on top and marked active.
        window->findChild<QAction*>(QStringLiteral("modelRegistryAction"))->trigger();
        auto* table = window->findChild<QTableWidget*>(QStringLiteral("registryTable"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 2);
        QVERIFY(table->item(0, ModelRegistryPanel::VersionColumn)->text().contains(QStringLiteral("active")));
        QVERIFY(!table->item(1, ModelRegistryPanel::VersionColumn)->text().contains(QStringLiteral("active")));

        // Rollback to 1: one click and a confirmation.
        auto* rollback = window->findChild<QPushButton*>(QStringLiteral("rollbackButton"));
        QVERIFY(!rollback->isEnabled()); // nothing selected yet
        table->selectRow(1);
        QVERIFY(rollback->isEnabled());
        dialogs().setAnswer(QMessageBox::Yes);
        QSignalSpy activated(workflow, &RetrainWorkflow::modelActivated);
        QTest::mouseClick(rollback, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(activated.count(), 1, 5000);
        QCOMPARE(dialogs().seen().size(), 1);
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
        QVERIFY(sameModel(window->model(), registry.load(1)));
        QVERIFY(table->item(1, ModelRegistryPanel::VersionColumn)->text().contains(QStringLiteral("active")));

        // A note, edited in the table, lands in the registry.
        table->item(1, ModelRegistryPanel::NoteColumn)->setText(QStringLiteral("first grid model"));
        QCOMPARE(registry.entry(1).note, std::string("first grid model"));
        QCOMPARE(table->item(1, ModelRegistryPanel::NoteColumn)->text(), QStringLiteral("first grid model"));

        // Documentation screenshots, on request: SNAPID_SCREENSHOT_DIR=docs/images.
        const QString shots = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
        if (!shots.isEmpty()) {
            const auto shoot = [&](const char* dockName, QSize size, const char* file) {
                auto* dock = window->findChild<QDockWidget*>(QLatin1String(dockName));
                dock->show();
                dock->setFloating(true);
                dock->resize(size);
                QTest::qWait(300);
                return dock->grab().save(QDir(shots).filePath(QLatin1String(file)));
            };
            QVERIFY(shoot("retrainReport", {760, 900}, "studio-retrain.png"));
            QVERIFY(shoot("modelRegistry", {900, 230}, "studio-retrain-registry.png"));
            QVERIFY(shoot("trainingSettings", {420, 900}, "studio-retrain-settings.png"));
        }
    }

    void rollbackAskedAndDeclinedChangesNothing() {
        const QString folder = makeProject(QStringLiteral("declined"));
        auto window = openWindow(folder);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        dialogs().setAnswer(QMessageBox::No);
        QVERIFY(!workflowOf(*window)->rollback(1));
        QCOMPARE(dialogs().seen().size(), 1);
        QCOMPARE(ModelRegistry(*window->project()).activeVersion(), std::optional<int>(2));
    }

    void failingGateAsksAndKeepsTheCurrentModel() {
        const QString folder = makeProject(QStringLiteral("gate"));
        auto window = openWindow(folder);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        const snapid::Model* before = window->model();

        // A gate this data cannot pass: 100 % validation success (the gate's range ends at 100 %).
        auto* minSuccess = window->findChild<QDoubleSpinBox*>(QStringLiteral("gateMinSuccessSpin"));
        QCOMPARE(minSuccess->maximum(), 100.0);
        minSuccess->setValue(100.0);
        QCOMPARE(workflowOf(*window)->settings().gate.minValidationSuccess, 1.0);
        dialogs().setAnswer(QMessageBox::No); // "Keep the current model"
        QCOMPARE(retrain(*window), QStringLiteral("kept"));
        QCOMPARE(dialogs().seen().size(), 1);
        QCOMPARE(dialogs().seen().front().title, QStringLiteral("Model below the acceptance gate"));
        QVERIFY(dialogs().seen().front().text.contains(QStringLiteral("below the minimum")));
        const ModelRegistry registry(*window->project());
        QCOMPARE(registry.versions().size(), std::size_t(1));
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
        QCOMPARE(window->model(), before); // not even reloaded
        QVERIFY(!workflowOf(*window)->lastCheck()->passed);

        // The same gate, answered "Deploy anyway": deployed, with the gate's verdict on record.
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        QCOMPARE(registry.activeVersion(), std::optional<int>(2));
        QCOMPARE(registry.entry(2).report["gate"]["passed"].get<bool>(), false);
        QVERIFY(!registry.entry(2).note.empty());
    }

    void cancelDuringTrainingLeavesTheRegistryUnchanged() {
        const QString folder = makeProject(QStringLiteral("cancel"));
        auto window = openWindow(folder);
        RetrainWorkflow* workflow = workflowOf(*window);
        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        window->findChild<QAction*>(QStringLiteral("retrainDeployAction"))->trigger();
        QVERIFY(workflow->isRunning());
        auto* cancel = window->findChild<QPushButton*>(QStringLiteral("retrainCancelButton"));
        QVERIFY(cancel && cancel->isEnabled());
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(finished.wait(kTrainingTimeout_ms));
        QCOMPARE(finished.front().at(0).toString(), QStringLiteral("cancelled"));
        QVERIFY(!workflow->isRunning());
        QVERIFY(!window->model());
        const ModelRegistry registry(*window->project());
        QVERIFY(registry.versions().empty());
        QVERIFY(!registry.activeVersion());
        QVERIFY(dialogs().seen().isEmpty());
    }

    void editedModelGoesThroughTheSamePath() {
        const QString folder = makeProject(QStringLiteral("edited"));
        auto window = openWindow(folder);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        RetrainWorkflow* workflow = workflowOf(*window);
        auto* deployEdited = window->findChild<QPushButton*>(QStringLiteral("deployEditedButton"));
        QVERIFY(deployEdited && !deployEdited->isEnabled()); // nothing edited yet

        auto* editor = window->dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor->setNodeLocked(snapid::Phase::Assembly, 0, true));
        QTRY_VERIFY_WITH_TIMEOUT(deployEdited->isEnabled(), 5000);
        const snapid::Model edited = editor->model();

        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        QTest::mouseClick(deployEdited, Qt::LeftButton);
        QVERIFY(finished.wait(kTrainingTimeout_ms));
        QCOMPARE(finished.front().at(0).toString(), QStringLiteral("deployed"));
        const ModelRegistry registry(*window->project());
        QCOMPARE(registry.activeVersion(), std::optional<int>(2));
        QCOMPARE(registry.entry(2).source, std::string("edited"));
        QVERIFY(registry.entry(2).report.is_object());
        QVERIFY(sameModel(window->model(), edited));
        QVERIFY(workflow->reportPanel()->reportText().contains(QStringLiteral("lock"), Qt::CaseInsensitive));
        QVERIFY(!deployEdited->isEnabled()); // deployed: nothing left to deploy
    }

    void aTreeEditIsRecalibratedAndTheReportSaysSo() {
        // An edit in the Studio's tree editor (the project's training data given with the model)
        // recalibrates the model; Deploy Edited Model's report shows it (method.md 15, item 6).
        const QString folder = makeProject(QStringLiteral("recalibrated"));
        auto window = openWindow(folder);
        QCOMPARE(retrain(*window), QStringLiteral("deployed"));
        RetrainWorkflow* workflow = workflowOf(*window);
        auto* deployEdited = window->findChild<QPushButton*>(QStringLiteral("deployEditedButton"));
        auto* editor = window->dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(deployEdited && editor);
        const snapid::Model trained = *window->model();
        QVERIFY(trained.phase(snapid::Phase::Assembly)->calibration.has_value());
        QVERIFY(trained.phase(snapid::Phase::Assembly)->tree.root().candidates.size() > 1);
        QSignalSpy edited(editor, &snapid::widgets::TreeEditorWidget::retrainingFinished);
        QVERIFY(editor->chooseCandidate(snapid::Phase::Assembly, 0, 1));
        QVERIFY(edited.wait(kTrainingTimeout_ms));
        QVERIFY2(edited.front().at(0).toBool() && edited.front().at(1).toString().contains(QStringLiteral("recalibrated on")),
                 qPrintable(edited.front().at(1).toString()));
        const snapid::Model recalibrated = editor->model();
        const auto& warnings = recalibrated.phase(snapid::Phase::Assembly)->trainingWarnings;
        QVERIFY(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("recalibrated on 5 out-of-fold trees") != std::string::npos;
        }));
        QTRY_VERIFY_WITH_TIMEOUT(deployEdited->isEnabled(), 5000);
        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        QTest::mouseClick(deployEdited, Qt::LeftButton);
        QVERIFY(finished.wait(kTrainingTimeout_ms));
        QVERIFY(sameModel(window->model(), recalibrated));
        const QString report = workflow->reportPanel()->reportText();
        QVERIFY2(report.contains(QStringLiteral("recalibrated on 5 out-of-fold trees of the edited tree")),
                 qPrintable(report.left(2000)));
        QVERIFY(!report.contains(QStringLiteral("not refitted")));
    }

    void deployDuringARunningTrialWaitsForTheCell() {
        const QString folder = makeProject(QStringLiteral("busy"));
        auto window = openWindow(folder);
        RetrainWorkflow* workflow = workflowOf(*window);
        QVERIFY(window->runOneTrial());
        QVERIFY(window->cellSession().isBusy());
        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        QVERIFY(workflow->retrainAndDeploy());
        QVERIFY(finished.wait(kTrainingTimeout_ms));
        QCOMPARE(finished.front().at(0).toString(), QStringLiteral("deployed"));
        QCOMPARE(ModelRegistry(*window->project()).activeVersion(), std::optional<int>(1));
        if (!window->cellSession().isBusy()) QSKIP("the trial ended before training did (a slow machine)");
        QVERIFY(workflow->isReloadPending());
        QVERIFY(!window->model()); // the running trial keeps what it started with
        QSignalSpy busy(&window->cellSession(), &snapid::studio::CellSession::busyChanged);
        QVERIFY(busy.wait(20000));
        QTRY_VERIFY_WITH_TIMEOUT(window->model() != nullptr, 5000);
        QVERIFY(!workflow->isReloadPending());
    }

    void recommendTSpanSweepsAndApplies() {
        const QString folder = makeProject(QStringLiteral("sweep"));
        auto window = openWindow(folder);
        RetrainWorkflow* workflow = workflowOf(*window);
        auto* target = window->findChild<QDoubleSpinBox*>(QStringLiteral("recommendTargetSpin"));
        target->setValue(50.0); // reachable early, so the test needs no long sweep to find one
        QSignalSpy swept(workflow, &RetrainWorkflow::sweepFinished);
        QTest::mouseClick(window->findChild<QPushButton*>(QStringLiteral("recommendTSpanButton")), Qt::LeftButton);
        QVERIFY(workflow->isRunning());
        QVERIFY(swept.wait(kTrainingTimeout_ms));
        QVERIFY(swept.front().at(0).toBool());
        const double recommended = swept.front().at(1).toDouble();
        QVERIFY(recommended >= 0.5 && recommended <= 4.0);
        auto* apply = window->findChild<QPushButton*>(QStringLiteral("applyRecommendedTSpan"));
        QVERIFY(apply->isEnabled());
        QTest::mouseClick(apply, Qt::LeftButton);
        QCOMPARE(window->findChild<QDoubleSpinBox*>(QStringLiteral("tSpanSpin"))->value(), recommended);
        QCOMPARE(Project::open(folder.toStdString()).settings()["training"]["t_span_s"].get<double>(), recommended);
    }

private:
    // A project holding the grid ("train", active) and the validation patterns ("valid", chosen
    // for validation, so no run needs a cross-validation).
    QString makeProject(const QString& name) {
        const QString folder = _projects.filePath(name);
        auto project = Project::create(folder.toStdString(), name.toStdString());
        project.saveDataset(gridDataset(), "train");
        project.saveDataset(validationDataset(), "valid");
        project.setActiveDataset("train");
        snapid::project::ProjectSettings settings;
        settings.validationDataset = "valid";
        settings.gate.minValidationSuccess = 0.5;
        settings.gate.nodeFloor = 0.0;
        snapid::project::storeProjectSettings(project.settings(), settings);
        project.save();
        return folder;
    }

    static std::unique_ptr<MainWindow> openWindow(const QString& folder) {
        auto window = std::make_unique<MainWindow>();
        window->setInteractive(false);
        window->resize(1400, 900);
        window->show();
        if (!window->openProject(folder)) return nullptr;
        return window;
    }

    static RetrainWorkflow* workflowOf(MainWindow& window) {
        return window.findChild<RetrainWorkflow*>(QStringLiteral("retrainWorkflow"));
    }

    // Retrain & Deploy from the Model menu's action; the run's outcome.
    QString retrain(MainWindow& window) {
        RetrainWorkflow* workflow = workflowOf(window);
        QSignalSpy finished(workflow, &RetrainWorkflow::runFinished);
        auto* action = window.findChild<QAction*>(QStringLiteral("retrainDeployAction"));
        if (!action || !action->isEnabled()) return QStringLiteral("not started");
        action->trigger();
        if (!finished.wait(kTrainingTimeout_ms)) return QStringLiteral("timed out");
        return finished.front().at(0).toString();
    }

    QTemporaryDir _projects;
};

QTEST_MAIN(TestStudioRetrain)
#include "tst_studio_retrain.moc"
