// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/SubtreeRetrainer.h"

#include "common/PhaseText.h"

#include "method/Error.h"

#include <QtConcurrent/QtConcurrentRun>

#include <map>

namespace snapid::widgets {

namespace {

constexpr int kPollIntervalMs = 100;

// Locked nodes regrown by rebuildSubtree come back with only their own split as candidate;
// the alternatives they had are still valid (same node, same folds), so they are carried over.
void keepLockedAlternatives(const Tree& before, Tree& after) {
    std::map<std::vector<int>, const TreeNode*> old;
    for (const auto& n : before.nodes) old[n.states] = &n;
    for (auto& n : after.nodes) {
        if (!n.locked || n.isLeaf() || n.candidates.size() > 1) continue;
        const auto it = old.find(n.states);
        if (it == old.end()) continue;
        const TreeNode& o = *it->second;
        if (o.component == n.component && o.positiveStates == n.positiveStates && o.candidates.size() > 1)
            n.candidates = o.candidates;
    }
}

} // namespace

SubtreeRetrainer::SubtreeRetrainer(QObject* parent) : QObject(parent) {
    _pollTimer.setInterval(kPollIntervalMs);
    connect(&_pollTimer, &QTimer::timeout, this, &SubtreeRetrainer::_poll);
    connect(&_watcher, &QFutureWatcher<RetrainResult>::finished, this, &SubtreeRetrainer::_done);
}

SubtreeRetrainer::~SubtreeRetrainer() {
    if (_shared) _shared->cancel = true;
    _watcher.disconnect(this);
    _watcher.waitForFinished();
}

void SubtreeRetrainer::cancel() {
    if (_shared) _shared->cancel = true;
}

bool SubtreeRetrainer::start(RetrainJob job) {
    if (isRunning()) return false;
    _busy = true;
    _recalibrationAnnounced = false;
    const quint64 jobId = ++_jobId;
    const PhaseModel* edited = job.before.phase(job.phase);
    _folds = edited && edited->calibration ? edited->calibration->folds : job.before.settings.folds;
    _shared = std::make_shared<Shared>();
    std::shared_ptr<Shared> shared = _shared;
    _watcher.setFuture(QtConcurrent::run([this, job = std::move(job), shared, jobId]() {
        TrainingControl control;
        control.cancel = &shared->cancel;
        control.threads = job.threads;
        control.onProgress = [shared](const TrainingProgress& p) {
            shared->candidatesDone = p.candidatesDone;
            shared->candidatesTotal = p.candidatesTotal;
            shared->nodeId = p.nodeId;
            shared->nodesDone = p.nodesDone;
        };
        return run(job, control, [this, shared, jobId] {
            shared->recalibrating = true;
            // Queued to the GUI thread: posted before the future's finished event, so it is
            // delivered before `finished`, however long the event loop is starved.
            QMetaObject::invokeMethod(this, [this, jobId] { _announceRecalibration(jobId); }, Qt::QueuedConnection);
        });
    }));
    _pollTimer.start();
    return true;
}

RetrainResult SubtreeRetrainer::run(const RetrainJob& job, const TrainingControl& control,
                                    const std::function<void()>& onRecalibrating) {
    RetrainResult result;
    try {
        if (!job.data) throw DataError(tr("no training data for this phase").toStdString());
        Model after = job.before;
        PhaseModel* pm = after.phase(job.phase);
        if (!pm)
            throw DataError(tr("the model has no %1 tree").arg(phaseLabelText(job.phase)).toStdString());
        TreeBuilder builder(*job.data, job.settings, control);
        Tree tree = builder.rebuildSubtree(pm->tree, job.nodeId, job.forced);
        keepLockedAlternatives(pm->tree, tree);
        pm->tree = std::move(tree);
        if (onRecalibrating && pm->calibration) onRecalibrating();
        TreeEdit edit;
        edit.nodeStates = job.before.phase(job.phase)->tree.node(job.nodeId).states;
        edit.splitChosen = job.forced.component || job.forced.positiveStates;
        result.calibration = recalibrateAfterEdit(after, job.training.get(), job.phase, &edit, control);
        result.after = std::move(after);
    } catch (const Cancelled&) {
        result.cancelled = true;
        result.error = tr("cancelled");
    } catch (const std::exception& e) {
        result.error = QString::fromStdString(e.what());
    }
    return result;
}

void SubtreeRetrainer::_poll() {
    if (_shared && !_shared->recalibrating)
        emit progressChanged(_shared->candidatesDone, _shared->candidatesTotal, _shared->nodeId, _shared->nodesDone);
}

void SubtreeRetrainer::_announceRecalibration(quint64 jobId) {
    if (jobId != _jobId || !_busy || _recalibrationAnnounced) return;
    _recalibrationAnnounced = true;
    emit recalibrationStarted(_folds);
}

void SubtreeRetrainer::_done() {
    _pollTimer.stop();
    _busy = false;
    RetrainResult result = _watcher.result();
    if (_shared && _shared->cancel && !result.cancelled) {
        result = {};
        result.cancelled = true;
        result.error = tr("cancelled");
    }
    emit finished(result);
}

} // namespace snapid::widgets
