// The Run dock's content: an insertion at an offset on the session's cell, its decision (banner,
// tree path, scatter point), the recovery plan (steps, 3-D path), Simulate on the virtual cell,
// Execute on the cell after a confirmation, every run logged in the project (runs/*.json, written
// off the GUI thread), the project's earlier runs listed from those logs (newest first; selecting
// one shows its decision and plan again), and a run added to the active dataset as a labelled trial.
#pragma once

#include "workflows/run/RunRecord.h"

#include "cell/RecoveryExecution.h"
#include "method/Model.h"

#include <QFutureWatcher>
#include <QPointer>
#include <QThreadPool>
#include <QTimer>
#include <QWidget>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QThread;

namespace snapid::studio {
class MainWindow;
}

namespace snapid::studio::run {

class RunPanel : public QWidget {
    Q_OBJECT
public:
    explicit RunPanel(MainWindow& window, QWidget* parent = nullptr);
    ~RunPanel() override;

    /// The runs of this session, oldest first; the last is the current one.
    const std::vector<RunRecord>& runs() const { return _runs; }
    /// The project's runs of earlier sessions, read from runs/*.json when the project opened,
    /// newest first (listed after this session's runs).
    const std::vector<LoggedRun>& earlierRuns() const { return _earlier; }
    const RunRecord* currentRun() const { return _runs.empty() ? nullptr : &_runs.back(); }
    /// The decision banner's text ("State 7: dx > 0, dθz < 0 — p 0.93").
    QString bannerText() const;
    /// Why Run is not possible now (no project, no model, the cell busy), or empty.
    QString runBlocker() const;
    /// The settings every run uses (identification thresholds, recovery steps, procedure).
    snapid::cell::RecoveryRunSettings& settings() { return _settings; }

    QSize sizeHint() const override { return {360, 640}; }

public slots:
    /// Starts an insertion at the offset fields (false, with the reason shown, when it cannot).
    bool runInsertion();
    /// Runs the current plan on the virtual cell (the session's when virtual, else a replica).
    bool simulate();
    /// Asks for confirmation, then runs the current plan on the session's cell.
    bool execute();
    /// Appends the current run's insertion to the active dataset as a labelled trial.
    bool addToDataset();
    void retranslateUi();

signals:
    void runIdentified(const QString& runId);
    /// A simulation or execution ended (or the run stopped or failed).
    void runEnded(const QString& runId);
    /// The current run's log was (re)written (on the log writer's thread; signalled on the GUI thread).
    void runLogged(const QString& file);
    /// The project's earlier runs were read (earlierRuns()).
    void earlierRunsLoaded();

private:
    struct ReplayFrame {
        double t_s = 0.0;
        std::array<double, 6> q{};
        snapid::cell::TaskPose tcp;
    };

    void updateUi();
    void onJobFinished(const QString& name, bool stopped, const QString& error);
    void onIdentified(const QString& runId, const snapid::cell::IdentifiedInsertion& insertion,
                      const snapid::cell::TaskPose& tcp);
    void onStep(const QString& runId, const snapid::cell::RecoveryStep& step);
    /// Another motion started (or the cell was opened again): pending plans no longer start where
    /// the arm is; they are discarded, saying so.
    void discardPendingPlans(const QString& why);
    /// The plan job found the arm away from the decision pose: refused, nothing moved.
    void onPlanRefused(const QString& runId, const QString& reason);
    /// Why the current run's plan cannot be simulated or executed now, or empty.
    QString planBlocker() const;
    /// Why a run was stopped: the latched stop's reason, else "stopped by the user".
    QString stopMessage() const;
    void onPlanDone(const QString& runId, bool onSession, bool simulation, const snapid::cell::PlanExecution& done);
    /// Queues the run's plan on the session's cell (Simulate on the virtual cell, or Execute).
    bool startPlanJob(const QString& jobName, const RunRecord& run, bool simulation);
    /// Reports a job's identification and plan steps to onStep() on the GUI thread.
    std::function<void(const snapid::cell::RecoveryStep&)> stepReporter(const QString& runId);
    bool simulateOnReplica(RunRecord& run);
    void startReplay(std::vector<ReplayFrame> frames);
    void onReplayTick();
    void showDecision(const RunRecord& run);
    void showPlan(const RunRecord& run);
    void clearViews();
    void log(RunRecord& run);
    void refreshRunsList();
    void readEarlierRuns();
    /// The list's selection: this session's run (its decision and plan again) or an earlier one.
    void onRunSelected();
    void showLoggedRun(const LoggedRun& run);
    /// True while the list shows a run other than the current one (Simulate, Execute, Add wait).
    bool viewingOtherRun() const;
    /// Selects no row: the views show the current (live) run.
    void followCurrentRun();
    RunRecord* findRun(const QString& id);
    QString planText(const snapid::MotionPlan& plan) const;
    QString limitsText() const;

    MainWindow& _window;
    snapid::cell::RecoveryRunSettings _settings;
    std::vector<RunRecord> _runs;
    std::vector<LoggedRun> _earlier;
    QFutureWatcher<LoggedRuns> _earlierScan;
    QThreadPool _logWriter; // one thread: a run's log writes stay in order
    std::shared_ptr<const snapid::Model> _runModel; // the model of the running insertion
    bool _busyHere = false;                         // one of our jobs (or the replica) is running

    QLabel* _cellLabel = nullptr;
    QDoubleSpinBox* _dx = nullptr;
    QDoubleSpinBox* _dtheta = nullptr;
    QSpinBox* _seed = nullptr;
    QPushButton* _run = nullptr;
    QLabel* _hint = nullptr;
    QLabel* _banner = nullptr;
    QListWidget* _steps = nullptr;
    QListWidget* _plan = nullptr;
    QPushButton* _simulate = nullptr;
    QPushButton* _execute = nullptr;
    QLabel* _outcome = nullptr;
    QListWidget* _runsList = nullptr;
    QPushButton* _add = nullptr;
    QTimer _refresh;

    // The replica of a real cell's plan: a fast virtual cell on its own thread, then replayed.
    QThread* _replica = nullptr;
    std::atomic<bool> _replicaCancel{false};
    std::vector<ReplayFrame> _replay;
    std::size_t _replayIndex = 0;
    qint64 _replayStart_ms = 0;
    QTimer _replayTimer;
};

} // namespace snapid::studio::run
