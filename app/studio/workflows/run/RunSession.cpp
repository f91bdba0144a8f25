// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/RunSession.h"
#include "CoreMessageText.h"

#include "workflows/run/PlanGuard.h"
#include "workflows/run/ReplicaSimulation.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"
#include "workflows/collection/TaughtStartArm.h"

#include <QCoreApplication>
#include <QDateTime>
#include <utility>
#include <QLoggingCategory>
#include <QPointer>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

Q_LOGGING_CATEGORY(lcRun, "snapid.studio.run")

namespace snapid::studio::run {

namespace {

const QString kInsertionJob = QStringLiteral("run: insertion");
const QString kSimulateJob = QStringLiteral("run: simulate");
const QString kExecuteJob = QStringLiteral("run: execute");

/// A motion's job name as the user knows the command.
QString motionName(const QString& job) {
    if (job == QLatin1String("trial")) return RunSession::tr("Run One Trial");
    if (job == kInsertionJob) return RunSession::tr("a new insertion");
    return job;
}

} // namespace

RunSession::RunSession(WorkflowContext& context, QObject* parent) : QObject(parent), _context(context) {
    CellSession& cell = _context.cellSession();
    connect(&cell, &CellSession::jobFinished, this, &RunSession::onJobFinished);
    connect(&cell, &CellSession::busyChanged, this, &RunSession::stateChanged);
    connect(&cell, &CellSession::cellOpened, this, [this] {
        discardPendingPlans(tr("the cell was opened again"));
        emit stateChanged();
    });
    connect(&cell, &CellSession::motionStarted, this, [this](const QString& job) {
        if (job != kSimulateJob && job != kExecuteJob) discardPendingPlans(tr("the arm moved (%1)").arg(motionName(job)));
    });
    _logWriter.setMaxThreadCount(1);
    connect(&_earlierScan, &QFutureWatcher<LoggedRuns>::finished, this, [this] {
        LoggedRuns found = _earlierScan.result();
        if (!_context.project() || found.projectFolder != _context.project()->folder()) return; // another project's
        for (const QString& error : found.errors) qCWarning(lcRun).noquote() << tr("Run log skipped: %1").arg(error);
        _earlier = std::move(found.runs);
        emit earlierRunsLoaded();
    });
    connect(&_context, &WorkflowContext::projectChanged, this, &RunSession::onProjectChanged);
    connect(&_replay, &PlanReplay::frame, this, &RunSession::replayFrame);
    connect(&_replay, &PlanReplay::finished, this, &RunSession::replayFinished);
}

RunSession::~RunSession() {
    _replicaCancel = true;
    if (_replica) _replica->wait();
    _logWriter.waitForDone(); // the last log lands on disk
    _earlierScan.waitForFinished();
}

void RunSession::onProjectChanged() {
    _runs.clear();
    _earlier.clear();
    emit projectReset();
    readEarlierRuns();
    emit stateChanged();
}

const RunRecord* RunSession::findRun(const QString& id) const {
    for (const auto& r : _runs)
        if (r.id == id) return &r;
    return nullptr;
}

RunRecord* RunSession::mutableRun(const QString& id) {
    return const_cast<RunRecord*>(std::as_const(*this).findRun(id));
}

QString RunSession::runBlocker() const {
    if (!_context.project()) return tr("No project: open or create one first.");
    if (!_context.model()) return tr("No model: train and deploy one (Model ▸ Retrain & Deploy) first.");
    CellSession& cell = _context.cellSession();
    if (cell.isConnecting()) return tr("The cell is connecting.");
    if (cell.kind() == CellSession::Kind::Ur3 && !cell.robotConnected()) return tr("The cell is not connected.");
    if (cell.isBusy() || _busy) return tr("The cell is busy.");
    if (cell.needsUser()) return tr("The safety stop needs the user's acknowledgement.");
    return {};
}

QString RunSession::planBlocker() const {
    const RunRecord* run = currentRun();
    if (!run || !run->plan) return tr("No plan: run an insertion first.");
    if (run->status == RunStatus::Discarded) return run->message;
    // The status word in the UI's language: the Run dock's translation of the run log's key word.
    if (run->status != RunStatus::Identified)
        return tr("Run %1's plan has been carried out (%2).")
            .arg(run->id, QCoreApplication::translate("snapid::studio::run::RunPanel", runStatusKey(run->status).toUtf8().constData()));
    return {};
}

bool RunSession::canAddToDataset() const {
    const RunRecord* run = currentRun();
    const auto* project = _context.project();
    return run && run->addedAsTrial.isEmpty() && runAsTrial(*run, "x").has_value() && project &&
           !project->activeDataset().empty();
}

bool RunSession::probesWhenUncertain() const {
    return _runModel && _settings.probeWhenUncertain && _runModel->hasProbing();
}

RunRecord* RunSession::newRun(const snapid::cell::PoseOffset& offset, std::uint64_t seed) {
    const CellSession& cell = _context.cellSession();
    auto& project = *_context.project();
    RunRecord run;
    run.id = nextRunId(project.folder());
    for (const auto& r : _runs)
        if (r.id >= run.id) run.id = QStringLiteral("r%1").arg(r.id.mid(1).toInt() + 1, 4, 10, QLatin1Char('0'));
    run.started = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    run.cell = cell.kind() == CellSession::Kind::Virtual ? QStringLiteral("virtual") : cell.robotName();
    run.modelVersion = QString::fromStdString(project.activeModel());
    run.offset.dx_mm = offset.dx_mm;
    run.offset.dtheta_z_deg = offset.dtheta_z_deg;
    run.seed = seed;
    // The start pose the collection wizard taught, so a run starts where the model's trials did.
    run.startPoseShift = taughtStartPoseShift(project);
    _runs.push_back(run);
    return &_runs.back();
}

QString RunSession::startInsertion(const snapid::cell::PoseOffset& requested, std::uint64_t seed) {
    if (const QString blocker = runBlocker(); !blocker.isEmpty()) return blocker;
    // The model as deployed now: a deploy during the run is picked up by the next one.
    _runModel = std::make_shared<const snapid::Model>(*_context.model());
    CellSession& cell = _context.cellSession();
    RunRecord* run = newRun(requested, seed);
    const auto model = _runModel;
    const auto settings = _settings;
    const auto offset = cell.kind() == CellSession::Kind::Virtual ? run->offset : snapid::cell::PoseOffset{};
    const auto shift = run->startPoseShift;
    const QString id = run->id;
    QPointer<RunSession> self(this);
    const auto onStep = stepReporter(id);
    const bool started = cell.runJob(kInsertionJob, [self, id, model, settings, offset, seed, shift, onStep](
                                                        const snapid::cell::CellDevices& devices,
                                                        const std::atomic<bool>& cancel) {
        TaughtStartArm arm(devices.arm, shift);
        const snapid::cell::CellDevices taught{arm, devices.sensor, devices.fixture, devices.phaseStarted};
        const auto insertion = snapid::cell::identifyInsertion(taught, *model, offset, seed, settings, onStep, &cancel);
        const auto tcp = devices.arm.tcpPose();
        if (self)
            QMetaObject::invokeMethod(self, [self, id, insertion, tcp] {
                if (self) self->onIdentified(id, insertion, tcp);
            }, Qt::QueuedConnection);
    });
    if (!started) {
        _runs.pop_back();
        return tr("The cell is busy.");
    }
    _busy = true;
    cell.setDisplayedOffset(offset);
    log(*run);
    emit runStarted(id);
    qCInfo(lcRun).noquote() << tr("Run %1: insertion at dx %2 mm, dθz %3° (model %4)")
                                   .arg(id)
                                   .arg(run->offset.dx_mm, 0, 'f', 2)
                                   .arg(run->offset.dtheta_z_deg, 0, 'f', 2)
                                   .arg(run->modelVersion);
    return {};
}

void RunSession::onStep(const QString& runId, const snapid::cell::RecoveryStep& step) {
    if (RunRecord* run = mutableRun(runId)) run->progress.push_back(step);
    emit stepReported(runId, step);
}

void RunSession::onIdentified(const QString& runId, const snapid::cell::IdentifiedInsertion& insertion,
                              const snapid::cell::TaskPose& tcp) {
    RunRecord* run = mutableRun(runId);
    if (!run) return;
    run->insertion = insertion;
    run->decisionPose = tcp;
    run->status = RunStatus::Identified;
    try {
        run->plan = snapid::planRecovery(insertion.decision.state,
                                         snapid::cell::plannedInsertedDepth_mm(insertion, _settings.recovery),
                                         _settings.recovery);
    } catch (const std::exception& e) {
        run->status = RunStatus::Failed;
        run->message = coreMessageText(e);
    }
    log(*run);
    emit runIdentified(runId);
}

QString RunSession::stopMessage() const {
    // The Studio's Stop latches with its reason ("Stop pressed", "closed during a motion", SIGTERM).
    const auto stop = _context.cellSession().safetyStop();
    return stop ? coreMessageText(stop->reason) : tr("stopped by the user");
}

void RunSession::discardPendingPlans(const QString& why) {
    for (RunRecord& run : _runs) {
        if (run.status != RunStatus::Identified || !run.plan) continue;
        run.status = RunStatus::Discarded;
        run.message = tr("Run %1's plan was discarded: %2 after the decision, so the plan would not start where it was "
                         "made. Run a new insertion.").arg(run.id, why);
        qCInfo(lcRun).noquote() << run.message;
        if (&run == currentRun()) emit message(run.message);
        log(run);
    }
    emit runsChanged();
}

void RunSession::onPlanRefused(const QString& runId, const QString& reason) {
    RunRecord* run = mutableRun(runId);
    if (!run) return;
    run->status = RunStatus::Discarded;
    run->message = reason;
    qCWarning(lcRun).noquote() << tr("Run %1: %2").arg(runId, reason);
    emit message(reason);
    log(*run);
    emit runsChanged();
}

const RunRecord* RunSession::runToCarryOut() {
    const RunRecord* run = currentRun();
    if (run && run->status == RunStatus::Discarded) emit message(run->message);
    if (!run || !run->plan || run->status != RunStatus::Identified || _busy) return nullptr;
    return run;
}

bool RunSession::simulate() {
    const RunRecord* run = runToCarryOut();
    if (!run) return false;
    if (_context.cellSession().kind() != CellSession::Kind::Virtual) return startReplica(*run);
    // The session's cell is the virtual cell: the plan runs on it, paced, and the views follow.
    if (!startPlanJob(kSimulateJob, *run, true)) return false;
    emit message(tr("Simulating the plan on the virtual cell …"));
    emit stateChanged();
    return true;
}

bool RunSession::execute() {
    const RunRecord* run = runToCarryOut();
    if (!run) return false;
    if (!startPlanJob(kExecuteJob, *run, false)) {
        emit message(tr("The cell is busy."));
        return false;
    }
    emit message(tr("Executing the plan on %1 … (Esc stops)").arg(_context.cellSession().robotName()));
    emit stateChanged();
    return true;
}

std::function<void(const snapid::cell::RecoveryStep&)> RunSession::stepReporter(const QString& runId) {
    QPointer<RunSession> self(this);
    return [self, runId](const snapid::cell::RecoveryStep& step) {
        if (self) QMetaObject::invokeMethod(self, [self, runId, step] { if (self) self->onStep(runId, step); }, Qt::QueuedConnection);
    };
}

bool RunSession::startPlanJob(const QString& jobName, const RunRecord& run, bool simulation) {
    const auto model = _runModel;
    const auto insertion = *run.insertion;
    const auto settings = _settings;
    const auto shift = run.startPoseShift;
    const auto decisionPose = run.decisionPose;
    const QString id = run.id;
    QPointer<RunSession> self(this);
    const auto onStep = stepReporter(id);
    const bool started = _context.cellSession().runJob(jobName, [self, id, model, insertion, settings, simulation, shift,
                                                                 decisionPose, onStep](const snapid::cell::CellDevices& devices,
                                                                                       const std::atomic<bool>& cancel) {
        // Where the arm is now, on the thread that moves it: nothing else can move it before the plan.
        const QString refusal = planPoseRefusal(id, decisionPose, devices.arm.tcpPose());
        if (!refusal.isEmpty()) {
            if (self) QMetaObject::invokeMethod(self, [self, id, refusal] { if (self) self->onPlanRefused(id, refusal); },
                                                Qt::QueuedConnection);
            return;
        }
        TaughtStartArm arm(devices.arm, shift);
        const snapid::cell::CellDevices taught{arm, devices.sensor, devices.fixture, devices.phaseStarted};
        const auto done = recoverUntilStopped(taught, *model, insertion, settings, onStep, cancel);
        if (self)
            QMetaObject::invokeMethod(self, [self, id, simulation, done] { if (self) self->onPlanDone(id, true, simulation, done); },
                                      Qt::QueuedConnection);
    });
    if (started) _busy = true;
    return started;
}

bool RunSession::startReplica(const RunRecord& run) {
    // A real cell: the plan runs on a fast virtual cell of its own, then is replayed in the viewer.
    const int state = run.plan->state;
    const snapid::cell::PoseOffset offset = replicaStartOffset(run.offset, state);
    if (offset.dx_mm != run.offset.dx_mm || offset.dtheta_z_deg != run.offset.dtheta_z_deg)
        qCInfo(lcRun).noquote() << tr("Run %1: the offset as fixtured (dx %2 mm, dθz %3°) is not in state %4's "
                                      "direction; the replica starts at dx %5 mm, dθz %6°")
                                       .arg(run.id)
                                       .arg(run.offset.dx_mm, 0, 'f', 2)
                                       .arg(run.offset.dtheta_z_deg, 0, 'f', 2)
                                       .arg(state)
                                       .arg(offset.dx_mm, 0, 'f', 2)
                                       .arg(offset.dtheta_z_deg, 0, 'f', 2);
    const auto model = _runModel;
    const auto insertion = *run.insertion;
    const auto settings = _settings;
    const QString id = run.id;
    const std::uint64_t seed = run.seed;
    _replicaCancel = false;
    QPointer<RunSession> self(this);
    _replica = QThread::create([self, this, id, model, insertion, settings, offset, seed] {
        ReplicaResult result = simulateOnReplica(*model, insertion, offset, seed, settings, _replicaCancel);
        if (self)
            QMetaObject::invokeMethod(self, [self, id, result = std::move(result)]() mutable {
                if (!self) return;
                if (!result.error.isEmpty())
                    qCWarning(lcRun).noquote() << tr("Run %1: simulation failed: %2").arg(id, result.error);
                self->_replay.start(std::move(result.frames));
                self->onPlanDone(id, false, true, result.done);
            }, Qt::QueuedConnection);
    });
    connect(_replica, &QThread::finished, this, [this] {
        _replica->deleteLater();
        _replica = nullptr;
    });
    _busy = true;
    emit message(tr("Simulating the plan on a virtual cell …"));
    _replica->start();
    emit stateChanged();
    return true;
}

void RunSession::onPlanDone(const QString& runId, bool onSession, bool simulation, const snapid::cell::RecoveryRun& done) {
    RunRecord* run = mutableRun(runId);
    if (!onSession) _busy = false;
    if (!run) return;
    const bool stopped = done.end == snapid::cell::PlanExecution::End::Stopped;
    if (simulation) {
        run->simulation = done;
        run->simulatedOnSessionCell = onSession;
    } else {
        run->execution = done;
    }
    if (stopped) {
        run->status = RunStatus::Stopped;
        run->message = stopMessage();
        emit message(simulation ? tr("Simulation stopped: the arm halted.") : tr("Execution stopped: the arm halted."));
    } else if (simulation && !onSession) {
        // The real cell has not moved: the plan can still be executed there.
        // The count includes the run's identified insertion, as `snapid run` counts it.
        const int n = done.attempts;
        emit message(done.seated ? tr("Simulation: the plan would seat the part on the virtual cell, after %n insertion(s).", nullptr, n)
                                 : tr("Simulation: the plan would NOT seat the part on the virtual cell (%n insertion(s)).", nullptr, n));
    } else {
        run->status = simulation ? RunStatus::Simulated : RunStatus::Executed;
        const int n = done.attempts;
        emit message(simulation ? (done.seated ? tr("Simulation: seated after %n insertion(s) — the plan recovers the part on the "
                                                    "virtual cell, where it has now been carried out (run a new insertion to try "
                                                    "again).", nullptr, n)
                                               : tr("Simulation: not seated after %n insertion(s) — the plan does not recover the "
                                                    "part here; it has been carried out (run a new insertion to try again).",
                                                    nullptr, n))
                                : (done.seated ? tr("Executed: seated after %n insertion(s).", nullptr, n)
                                               : tr("Executed: not seated after %n insertion(s).", nullptr, n)));
    }
    log(*run);
    emit runsChanged();
    emit runEnded(runId);
}

void RunSession::onJobFinished(const QString& name, bool stopped, const QString& error) {
    if (name != kInsertionJob && name != kSimulateJob && name != kExecuteJob) return;
    _busy = false;
    RunRecord* run = current();
    if (run && (stopped || !error.isEmpty())) {
        const bool recorded = (name == kSimulateJob && run->simulation) || (name == kExecuteJob && run->execution);
        if (!recorded || !error.isEmpty()) {
            // After a Stop the next motion is refused by the latch: the error is the latched stop.
            run->status = stopped ? RunStatus::Stopped : RunStatus::Failed;
            run->message = stopped && error.isEmpty() ? stopMessage() : error;
            emit runHalted(run->id, stopped, error, name != kInsertionJob);
            if (!error.isEmpty()) qCWarning(lcRun).noquote() << tr("Run %1: %2").arg(run->id, error);
            log(*run);
            emit runsChanged();
            emit runEnded(run->id);
        }
    }
    emit stateChanged();
}

bool RunSession::addToDataset() {
    RunRecord* run = current();
    auto* project = _context.project();
    if (!run || !project || project->activeDataset().empty()) return false;
    try {
        snapid::Dataset header;
        header.name = project->activeDataset();
        snapid::DatasetAppender appender(project->datasetFolder(project->activeDataset()), header);
        std::string trialId = "run_" + run->id.toStdString();
        for (int k = 2; appender.contains(trialId); ++k) trialId = "run_" + run->id.toStdString() + "_" + std::to_string(k);
        const auto trial = runAsTrial(*run, trialId);
        if (!trial) return false;
        appender.append(*trial);
        run->addedAsTrial = QString::fromStdString(trialId);
    } catch (const std::exception& e) {
        qCWarning(lcRun).noquote() << tr("Run %1: cannot add to the dataset: %2").arg(run->id, coreMessageText(e));
        return false;
    }
    log(*run);
    _context.reloadDataset();
    emit message(tr("Added to dataset '%1' as trial %2.").arg(QString::fromStdString(project->activeDataset()), run->addedAsTrial));
    emit runsChanged();
    return true;
}

void RunSession::log(const RunRecord& run) {
    if (!_context.project()) return;
    // Written on the log writer's one thread, in order: the log holds the recorded phases, whose
    // JSON takes longer than a frame to write.
    const std::filesystem::path folder = _context.project()->folder();
    _logWriter.start([this, folder, run] {
        QString error;
        try {
            writeRunLog(folder, run);
        } catch (const std::exception& e) {
            error = coreMessageText(e); // in the UI's language (translate() is thread-safe)
        }
        const QString file = QString::fromStdString(runLogFile(folder, run).string());
        // `this` outlives the writer (the destructor waits for it); the call is dropped if it goes.
        QMetaObject::invokeMethod(this, [this, id = run.id, file, error] {
            if (!error.isEmpty()) qCWarning(lcRun).noquote() << tr("Run %1: cannot write its log: %2").arg(id, error);
            else emit runLogged(file);
        }, Qt::QueuedConnection);
    });
}

void RunSession::readEarlierRuns() {
    if (!_context.project()) return;
    const std::filesystem::path folder = _context.project()->folder();
    _earlierScan.setFuture(QtConcurrent::run([folder] { return readRunLogs(folder); }));
}

} // namespace snapid::studio::run
