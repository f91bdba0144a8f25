// SPDX-License-Identifier: Apache-2.0
// The Run workflow without its widgets: the runs of this session and their state (running,
// identified, simulated, executed, stopped, failed, discarded) and their jobs on the session's cell:
// identify (an insertion at an offset, stopped at t_span), plan, simulate (on the session's virtual
// cell, or on a replica of a real cell's plan, then replayed), execute (both with the recovery loop
// of `snapid run`: recoverFrom, retried up to the settings' maxRetries), every run logged in the
// project (runs/*.json, written off the GUI thread, in order), the project's earlier runs read from
// those logs, and a run added to the active dataset as a labelled trial. RunPanel shows it.
#pragma once

#include "workflows/run/PlanReplay.h"
#include "workflows/run/RunRecord.h"

#include "cell/RecoveryRunner.h"
#include "method/Model.h"

#include <QFutureWatcher>
#include <QObject>
#include <QThreadPool>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QThread;

namespace snapid::studio {
class WorkflowContext;
}

namespace snapid::studio::run {

class RunSession : public QObject {
    Q_OBJECT
public:
    explicit RunSession(WorkflowContext& context, QObject* parent = nullptr);
    ~RunSession() override;

    /// The runs of this session, oldest first; the last is the current one.
    const std::vector<RunRecord>& runs() const { return _runs; }
    /// The project's runs of earlier sessions, read from runs/*.json when the project opened,
    /// newest first.
    const std::vector<LoggedRun>& earlierRuns() const { return _earlier; }
    const RunRecord* currentRun() const { return _runs.empty() ? nullptr : &_runs.back(); }
    const RunRecord* findRun(const QString& id) const;
    /// The settings every run uses (identification thresholds, recovery steps, procedure).
    snapid::cell::RecoveryRunSettings& settings() { return _settings; }
    const snapid::cell::RecoveryRunSettings& settings() const { return _settings; }

    /// One of this session's jobs (or the replica) is running.
    bool isBusy() const { return _busy; }
    /// Why a run cannot start now (no project, no model, the cell busy), or empty.
    QString runBlocker() const;
    /// Why the current run's plan cannot be simulated or executed now, or empty.
    QString planBlocker() const;
    /// The current run can be appended to the active dataset (an outcome, a defined label, not yet added).
    bool canAddToDataset() const;
    /// The running model decides an uncertain identification by probing (the banner says so).
    bool probesWhenUncertain() const;

    /// Starts an insertion at `offset` (the commanded offset on the virtual cell, as fixtured on a
    /// real one). Empty when started, else why not.
    QString startInsertion(const snapid::cell::PoseOffset& offset, std::uint64_t seed);
    /// The current run when its plan can be carried out now; nullptr otherwise (a discarded plan
    /// says why through message()).
    const RunRecord* runToCarryOut();
    /// Runs the current plan on the virtual cell (the session's when virtual, else a replica).
    bool simulate();
    /// Runs the current plan on the session's cell (the panel asks the user first).
    bool execute();
    /// Appends the current run's insertion to the active dataset as a labelled trial.
    bool addToDataset();

signals:
    /// An insertion started: the run is the current one.
    void runStarted(const QString& runId);
    /// A job reported a step of `runId` (identification, probing, plan steps).
    void stepReported(const QString& runId, const snapid::cell::RecoveryStep& step);
    void runIdentified(const QString& runId);
    /// A job of the current run was stopped or failed (`planJob`: simulate or execute).
    void runHalted(const QString& runId, bool stopped, const QString& error, bool planJob);
    /// A simulation or execution ended (or the run stopped or failed).
    void runEnded(const QString& runId);
    /// The current run's log was (re)written (on the log writer's thread; signalled on the GUI thread).
    void runLogged(const QString& file);
    /// The project's earlier runs were read (earlierRuns()).
    void earlierRunsLoaded();
    /// A run's record changed (status, plan, outcome, dataset trial).
    void runsChanged();
    /// The session or the cell became busy or idle, or the cell was opened again.
    void stateChanged();
    /// What happened to the current run, for the user ("Simulation: seated …").
    void message(const QString& text);
    /// Another project: the runs are gone.
    void projectReset();
    /// The replica's motion, replayed (PlanReplay).
    void replayFrame(const snapid::studio::run::ReplayFrame& frame);
    void replayFinished();

private:
    void onProjectChanged();
    void onJobFinished(const QString& name, bool stopped, const QString& error);
    void onIdentified(const QString& runId, const snapid::cell::IdentifiedInsertion& insertion,
                      const snapid::cell::TaskPose& tcp);
    void onStep(const QString& runId, const snapid::cell::RecoveryStep& step);
    /// Another motion started (or the cell was opened again): pending plans no longer start where
    /// the arm is; they are discarded, saying so.
    void discardPendingPlans(const QString& why);
    /// The plan job found the arm away from the decision pose: refused, nothing moved.
    void onPlanRefused(const QString& runId, const QString& reason);
    /// Why a run was stopped: the latched stop's reason, else "stopped by the user".
    QString stopMessage() const;
    void onPlanDone(const QString& runId, bool onSession, bool simulation, const snapid::cell::RecoveryRun& done);
    /// Queues the run's plan on the session's cell (Simulate on the virtual cell, or Execute).
    bool startPlanJob(const QString& jobName, const RunRecord& run, bool simulation);
    /// Reports a job's identification and plan steps to onStep() on the GUI thread.
    std::function<void(const snapid::cell::RecoveryStep&)> stepReporter(const QString& runId);
    bool startReplica(const RunRecord& run);
    RunRecord* newRun(const snapid::cell::PoseOffset& offset, std::uint64_t seed);
    RunRecord* mutableRun(const QString& id);
    RunRecord* current() { return _runs.empty() ? nullptr : &_runs.back(); }
    void log(const RunRecord& run);
    void readEarlierRuns();

    WorkflowContext& _context;
    snapid::cell::RecoveryRunSettings _settings;
    std::vector<RunRecord> _runs;
    std::vector<LoggedRun> _earlier;
    QFutureWatcher<LoggedRuns> _earlierScan;
    QThreadPool _logWriter; // one thread: a run's log writes stay in order
    std::shared_ptr<const snapid::Model> _runModel; // the model of the running insertion
    bool _busy = false;                             // one of our jobs (or the replica) is running

    // The replica of a real cell's plan: a fast virtual cell on its own thread, then replayed.
    QThread* _replica = nullptr;
    std::atomic<bool> _replicaCancel{false};
    PlanReplay _replay;
};

} // namespace snapid::studio::run
