// SPDX-License-Identifier: Apache-2.0
// Regrows one subtree of a model off the GUI thread (TreeBuilder::rebuildSubtree on a worker),
// then fits its self-calibration again (recalibrateAfterEdit), with the subtree's progress polled
// from the worker, the recalibration's start announced by it, and cancel, for the tree editor's edits.
#pragma once

#include "method/EditRecalibration.h"
#include "method/Model.h"
#include "method/TreeBuilder.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>

namespace snapid::widgets {

/// What to rebuild: the subtree under `nodeId` of `phase` in `before`, with `forced` imposed on
/// the node, grown from `data` (the phase's training curves) under `settings`; `training` (the
/// model's training trials) recalibrates the edited model, which without it is marked stale.
struct RetrainJob {
    Model before;
    std::shared_ptr<const PhaseTrainingData> data;
    std::shared_ptr<const Dataset> training;
    TrainingSettings settings;
    Phase phase = Phase::Assembly;
    int nodeId = 0;
    ForcedSplit forced;
    int threads = 0; ///< 0: all cores (the result does not depend on it)
};

struct RetrainResult {
    std::optional<Model> after; ///< the edited model, when it worked
    QString error;              ///< what went wrong otherwise
    bool cancelled = false;
    EditRecalibration calibration; ///< what recalibrateAfterEdit did with `after`
};

class SubtreeRetrainer : public QObject {
    Q_OBJECT
public:
    explicit SubtreeRetrainer(QObject* parent = nullptr);
    /// Cancels a running job and waits for its worker.
    ~SubtreeRetrainer() override;

    /// Starts `job` on a worker thread; false when one is already running.
    bool start(RetrainJob job);
    /// From start() until `finished` has been emitted (so the result of a job that has just
    /// ended on its worker is never overtaken by a new one).
    bool isRunning() const { return _busy; }
    /// Asks the worker to stop; `finished` then reports a cancelled result (also when the work
    /// happened to complete in the meantime: a cancel always wins).
    void cancel();

    /// The work itself, on the calling thread; `onRecalibrating` is called when the subtree has
    /// grown and the recalibration starts.
    static RetrainResult run(const RetrainJob& job, const TrainingControl& control,
                             const std::function<void()>& onRecalibrating = {});

signals:
    /// While the subtree grows.
    void progressChanged(int candidatesDone, int candidatesTotal, int nodeId, int nodesDone);
    /// Once per job that recalibrates, when the recalibration on `folds` folds starts (its fold
    /// trees train side by side: no candidate count to show); always before that job's `finished`.
    void recalibrationStarted(int folds);
    void finished(const snapid::widgets::RetrainResult& result);

private:
    struct Shared {
        std::atomic<bool> cancel{false};
        std::atomic<int> candidatesDone{0};
        std::atomic<int> candidatesTotal{0};
        std::atomic<int> nodeId{0};
        std::atomic<int> nodesDone{0};
        std::atomic<bool> recalibrating{false};
    };
    void _poll();
    void _announceRecalibration(quint64 jobId);
    void _done();

    std::shared_ptr<Shared> _shared;
    bool _busy = false;
    bool _recalibrationAnnounced = false;
    quint64 _jobId = 0; ///< of the running job: an announcement of another is dropped
    int _folds = 0; ///< of the running job's model
    QFutureWatcher<RetrainResult> _watcher;
    QTimer _pollTimer;
};

} // namespace snapid::widgets
