// SPDX-License-Identifier: Apache-2.0
// The Run workflow's session without any widget (QCoreApplication only): on the virtual cell with
// a model trained here, an insertion at (1.5 mm, -1.5 deg) is identified as state 7 and planned;
// Simulate seats the part; Simulate runs `snapid run`'s recovery loop (the same insertions,
// decisions and final offset as runRecovery, up to the settings' maxRetries); every change is logged in the project; another motion on the cell
// discards a pending plan, saying why; the run is added to the active dataset as a trial labelled
// 7; the logs are read back as the project's earlier runs; the replica's start offset follows the
// core's state rule.
#include "CellSession.h"
#include "workflows/WorkflowContext.h"
#include "workflows/run/ReplicaSimulation.h"
#include "workflows/run/RunSession.h"

#include "cell/BatchSimulation.h"
#include "cell/RecoveryRunner.h"
#include "cell/PaperCampaigns.h"
#include "cell/StateRule.h"
#include "cell/VirtualCell.h"
#include "common/TrialSelection.h"
#include "method/AllocatorTuning.h"
#include "method/ModelFormat.h"
#include "method/State.h"
#include "method/Trainer.h"
#include "project/Project.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <fstream>
#include <optional>

using snapid::studio::run::RunSession;
using snapid::studio::run::RunStatus;

namespace {

/// The documents and cell a session works on, as real objects: the project and model read from
/// disk, the virtual cell on the cell session's thread.
class TestContext : public snapid::studio::WorkflowContext {
public:
    explicit TestContext(const std::filesystem::path& folder)
        : _project(snapid::project::Project::open(folder)), _model(snapid::loadModel(_project->modelFile(_project->activeModel()))) {}

    snapid::project::Project* project() override { return _project ? &*_project : nullptr; }
    const snapid::Model* model() const override { return _withModel ? &_model : nullptr; }
    snapid::studio::CellSession& cellSession() override { return _cell; }
    snapid::widgets::TrialSelection& selection() override { return _selection; }
    bool reloadDataset() override {
        ++reloads;
        return true;
    }
    const snapid::Dataset* dataset() const override { return nullptr; } // the session never reads it
    const QSet<QString>& excludedTrials() const override { return _excluded; }
    bool saveProject() override {
        if (!_project) return false;
        _project->save();
        return true;
    }
    bool reloadModel() override {
        if (!_project) return false;
        _model = snapid::loadModel(_project->modelFile(_project->activeModel()));
        emit modelChanged();
        return true;
    }
    void showDataset(const std::string& name, snapid::Dataset) override { _project->setActiveDataset(name); }
    void reopenProject(const std::filesystem::path& folder) {
        _project = snapid::project::Project::open(folder);
        emit projectChanged();
    }
    void setModelDeployed(bool deployed) { _withModel = deployed; }

    int reloads = 0;

private:
    std::optional<snapid::project::Project> _project;
    snapid::Model _model;
    bool _withModel = true;
    snapid::studio::CellSession _cell;
    snapid::widgets::TrialSelection _selection;
    QSet<QString> _excluded;
};

nlohmann::json readJson(const QString& file) {
    std::ifstream in(file.toStdString());
    return nlohmann::json::parse(in, nullptr, false);
}

snapid::cell::PoseOffset offset(double dx, double dth) {
    snapid::cell::PoseOffset o;
    o.dx_mm = dx;
    o.dtheta_z_deg = dth;
    return o;
}

} // namespace

class TestRunSession : public QObject {
    Q_OBJECT
    QTemporaryDir _folder;
    std::filesystem::path _project;

    bool identify(RunSession& session, const snapid::cell::PoseOffset& at, std::uint64_t seed = 2) {
        QSignalSpy identified(&session, &RunSession::runIdentified);
        if (!QTest::qWaitFor([&] { return session.runBlocker().isEmpty(); }, 5000)) return false;
        if (!session.startInsertion(at, seed).isEmpty()) return false;
        return identified.wait(20000);
    }

    /// `snapid run`'s loop (runRecovery) on a virtual cell of its own with the project's model.
    snapid::cell::RecoveryRun recoverAsTheCliDoes(const snapid::cell::PoseOffset& at, std::uint64_t seed, int maxRetries) {
        const auto project = snapid::project::Project::open(_project);
        const snapid::Model model = snapid::loadModel(project.modelFile(project.activeModel()));
        snapid::cell::VirtualCell cell;
        snapid::cell::RecoveryRunSettings settings;
        settings.recovery.maxRetries = maxRetries;
        return snapid::cell::runRecovery(cell.devices(), model, at, seed, settings);
    }

    /// Identify and Simulate at `at` on the session's virtual cell; the simulation, or nothing.
    std::optional<snapid::cell::RecoveryRun> simulateInTheStudio(const snapid::cell::PoseOffset& at, std::uint64_t seed,
                                                                 int maxRetries) {
        TestContext context(_project);
        RunSession session(context);
        session.settings().recovery.maxRetries = maxRetries;
        if (!identify(session, at, seed)) return std::nullopt;
        QSignalSpy ended(&session, &RunSession::runEnded);
        if (!QTest::qWaitFor([&] { return !session.isBusy() && !context.cellSession().isBusy(); }, 5000)) return std::nullopt;
        if (!session.simulate() || !ended.wait(60000)) return std::nullopt;
        return session.currentRun()->simulation;
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setApplicationName(QStringLiteral("tst_studio_run_session"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_folder.isValid());
        _project = _folder.filePath(QStringLiteral("project")).toStdString();
        const snapid::Dataset dataset = snapid::cell::simulatePlan(snapid::cell::paperTrainingPlan(0, 3), "grid");
        auto project = snapid::project::Project::create(_project, "run session test");
        project.saveDataset(dataset, "train");
        project.setActiveDataset("train");
        snapid::saveModel(snapid::trainModel(dataset, snapid::TrainingSettings{}), project.modelFile("v1"));
        project.setActiveModel("v1");
        project.save();
    }

    void withoutAModelNoRunStarts() {
        TestContext context(_project);
        context.setModelDeployed(false);
        RunSession session(context);
        QVERIFY(session.runBlocker().contains(QStringLiteral("No model")));
        QCOMPARE(session.startInsertion(offset(1.5, -1.5), 2), session.runBlocker());
        QVERIFY(session.runs().empty());
        QVERIFY(!session.simulate());
        QVERIFY(!session.execute());
    }

    void aRunIsIdentifiedSimulatedLoggedAndAdded() {
        TestContext context(_project);
        context.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        RunSession session(context);
        QSignalSpy logged(&session, &RunSession::runLogged);
        QVERIFY(identify(session, offset(1.5, -1.5)));
        const auto* run = session.currentRun();
        QCOMPARE(run->status, RunStatus::Identified);
        QCOMPARE(run->insertion->decision.state, 7);
        QCOMPARE(run->plan->state, 7);
        QCOMPARE(run->plan->steps.size(), std::size_t(3));
        QVERIFY(!run->progress.empty()); // the identification's steps were reported
        QVERIFY(session.planBlocker().isEmpty());
        QVERIFY(!session.canAddToDataset()); // no outcome yet

        QSignalSpy ended(&session, &RunSession::runEnded);
        QSignalSpy messages(&session, &RunSession::message);
        QTRY_VERIFY(!session.isBusy() && !context.cellSession().isBusy());
        QVERIFY(session.simulate());
        QVERIFY(!session.simulate()); // one plan job at a time
        QVERIFY(ended.wait(20000));
        QCOMPARE(session.currentRun()->status, RunStatus::Simulated);
        QVERIFY(session.currentRun()->simulation->seated);
        QVERIFY(session.currentRun()->simulatedOnSessionCell);
        QVERIFY(messages.last().at(0).toString().contains(QStringLiteral("seated")));
        QVERIFY(session.planBlocker().contains(QStringLiteral("carried out")));
        QVERIFY(!session.execute()); // the plan was carried out

        // The log, written off the GUI thread, holds the final status.
        QTRY_VERIFY(!logged.isEmpty() && readJson(logged.last().at(0).toString()).value("status", std::string()) == "simulated");
        const QString file = logged.last().at(0).toString();
        QCOMPARE(readJson(file).at("outcome").get<std::string>(), std::string("seated"));

        QTRY_VERIFY(session.canAddToDataset());
        QVERIFY(session.addToDataset());
        QCOMPARE(context.reloads, 1);
        QCOMPARE(session.currentRun()->addedAsTrial, QStringLiteral("run_") + session.currentRun()->id);
        QVERIFY(!session.canAddToDataset());
        const auto project = snapid::project::Project::open(_project);
        const snapid::Dataset dataset = project.loadActiveDataset();
        const snapid::Trial* added = dataset.findTrial("run_" + session.currentRun()->id.toStdString());
        QVERIFY(added);
        QCOMPARE(*added->state, 7);
        QTRY_VERIFY(readJson(file).value("dataset_trial", std::string()) == added->id);
    }

    void anotherMotionDiscardsThePendingPlan() {
        TestContext context(_project);
        context.cellSession().virtualCell().setPacing(snapid::cell::Pacing::RealTime, 4.0);
        RunSession session(context);
        QVERIFY(identify(session, offset(-1.5, 1.5)));
        QCOMPARE(session.currentRun()->status, RunStatus::Identified);
        QTRY_VERIFY(!session.isBusy() && !context.cellSession().isBusy());
        QSignalSpy messages(&session, &RunSession::message);
        QVERIFY(context.cellSession().runTrial(QStringLiteral("other"), offset(0.0, 0.0), 3));
        QTRY_COMPARE(session.currentRun()->status, RunStatus::Discarded);
        QVERIFY(session.currentRun()->message.contains(QStringLiteral("discarded")));
        QVERIFY(!messages.isEmpty());
        QTRY_VERIFY(!context.cellSession().isBusy());
        messages.clear();
        QVERIFY(!session.simulate());
        QCOMPARE(messages.size(), 1); // says why: the discard's reason
        QCOMPARE(messages.last().at(0).toString(), session.currentRun()->message);
    }

    void theLogsAreReadBackAsEarlierRuns() {
        TestContext context(_project);
        RunSession session(context);
        QSignalSpy loaded(&session, &RunSession::earlierRunsLoaded);
        context.reopenProject(_project);
        QVERIFY(loaded.wait(10000));
        QVERIFY(session.runs().empty());
        // The two runs above, newest first: the discarded one, then the one added to the dataset.
        QCOMPARE(session.earlierRuns().size(), std::size_t(2));
        QCOMPARE(session.earlierRuns()[0].status, QStringLiteral("discarded"));
        QCOMPARE(session.earlierRuns()[1].status, QStringLiteral("simulated"));
        QCOMPARE(session.earlierRuns()[1].decision->state, 7);
        QVERIFY(!session.earlierRuns()[1].datasetTrial.isEmpty());
    }

    void simulateRetriesAsSnapidRunDoes() {
        // At (2.0 mm, 0 deg), seed 2, `snapid run`'s loop seats the part at its third insertion.
        const auto at = offset(2.0, 0.0);
        const auto cli = recoverAsTheCliDoes(at, 2, 3);
        QCOMPARE(cli.attempts, 3);
        QVERIFY(cli.seated);
        // The Studio's Simulate with the cell's default 3 retries: the same insertions, decisions
        // and corrections, seated at the same offset.
        QCOMPARE(snapid::cell::RecoveryRunSettings{}.recovery.maxRetries, 3);
        const auto studio = simulateInTheStudio(at, 2, 3);
        QVERIFY(studio);
        QCOMPARE(studio->end, snapid::cell::PlanExecution::End::Completed);
        QCOMPARE(studio->attempts, cli.attempts);
        QCOMPARE(studio->seated, cli.seated);
        QCOMPARE(studio->finalOffset.dx_mm, cli.finalOffset.dx_mm);
        QCOMPARE(studio->finalOffset.dtheta_z_deg, cli.finalOffset.dtheta_z_deg);
        QCOMPARE(studio->decisions.size(), cli.decisions.size());
        for (std::size_t i = 0; i < cli.decisions.size(); ++i)
            QCOMPARE(studio->decisions[i].state, cli.decisions[i].state);
        // Every insertion after the first was identified again (its steps carry its attempt).
        QCOMPARE(studio->steps.back().attempt, 3);
    }

    void simulateStopsAtTheRetryLimit() {
        // One retry allowed: both stop after the second insertion, not seated, and say so.
        const auto at = offset(2.0, 0.0);
        const auto cli = recoverAsTheCliDoes(at, 2, 1);
        QCOMPARE(cli.attempts, 2);
        QVERIFY(!cli.seated);
        const auto studio = simulateInTheStudio(at, 2, 1);
        QVERIFY(studio);
        QCOMPARE(studio->attempts, 2);
        QVERIFY(!studio->seated);
        QCOMPARE(studio->steps.back().kind, snapid::cell::RecoveryStepKind::Outcome);
        QCOMPARE(studio->steps.back().description, std::string("not seated: no retries left"));
    }

    void theReplicaStartsInThePlansState() {
        // In state 7's direction (the core's rule, dead zone 0.75): the offset as fixtured.
        QCOMPARE(snapid::cell::offsetDirectionState({1.5, -1.5}), 7);
        const auto same = snapid::studio::run::replicaStartOffset(offset(1.0, -2.0), 7);
        QCOMPARE(same.dx_mm, 1.0);
        QCOMPARE(same.dtheta_z_deg, -2.0);
        // Inside the dead zone in dθz: another state; the replica starts 1.5 / 1.5 in state 7's direction.
        const auto moved = snapid::studio::run::replicaStartOffset(offset(1.0, -0.5), 7);
        QCOMPARE(moved.dx_mm, 1.5 * snapid::stateDxSign(7));
        QCOMPARE(moved.dtheta_z_deg, 1.5 * snapid::stateDthetaSign(7));
        QCOMPARE(snapid::cell::offsetDirectionState({moved.dx_mm, moved.dtheta_z_deg}), 7);
        // Both inside the dead zone is the success state's direction.
        QCOMPARE(snapid::cell::offsetDirectionState({0.5, -0.5}), snapid::kSuccessState);
    }
};

QTEST_GUILESS_MAIN(TestRunSession)
#include "tst_studio_run_session.moc"
