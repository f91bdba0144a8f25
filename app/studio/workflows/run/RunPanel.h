// SPDX-License-Identifier: Apache-2.0
// The Run dock's content: it shows a RunSession. The offset fields and Run insertion, the decision
// (banner, steps; the tree path and scatter point through the workflow views), the recovery plan
// (steps, 3-D path), Simulate, Execute after a confirmation, the list of this session's and the
// project's earlier runs (newest first; selecting one shows its decision and plan again) and
// Add to dataset.
#pragma once

#include "workflows/CheckedSpinBox.h"
#include "workflows/run/RunSession.h"

#include <QTimer>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;

class QBoxLayout;

namespace snapid::studio {
class WorkflowViews;
}

namespace snapid::studio::run {

class RunPanel : public QWidget {
    Q_OBJECT
public:
    RunPanel(WorkflowContext& context, WorkflowViews& views, QWidget* parent = nullptr);
    ~RunPanel() override;

    RunSession& session() { return *_session; }
    /// The runs of this session, oldest first; the last is the current one.
    const std::vector<RunRecord>& runs() const { return _session->runs(); }
    /// The project's runs of earlier sessions, newest first (listed after this session's runs).
    const std::vector<LoggedRun>& earlierRuns() const { return _session->earlierRuns(); }
    /// Whether a run of this session or an earlier one of the project seated the part.
    bool anyRunSeated() const;
    const RunRecord* currentRun() const { return _session->currentRun(); }
    /// The decision banner's text ("State 7: dx > 0, dθz < 0 — p 0.93").
    QString bannerText() const;
    /// Why Run is not possible now (no project, no model, the cell busy), or empty.
    QString runBlocker() const { return _session->runBlocker(); }
    /// The settings every run uses (identification thresholds, recovery steps, procedure).
    snapid::cell::RecoveryRunSettings& settings() { return _session->settings(); }

    QSize sizeHint() const override { return {360, 640}; }

public slots:
    /// Starts an insertion at the offset fields (false, with the reason shown, when it cannot).
    bool runInsertion();
    /// Why the offset fields cannot be used (an entry that is not a number in range), or empty.
    QString entryProblem() const;
    /// Runs the current plan on the virtual cell (the session's when virtual, else a replica).
    bool simulate();
    /// Asks for confirmation, then runs the current plan on the session's cell.
    bool execute();
    /// Appends the current run's insertion to the active dataset as a labelled trial.
    bool addToDataset();
    void retranslateUi();

protected:
    /// A wide panel (the Run dock in the tree editor's row) sets its columns side by side.
    void resizeEvent(QResizeEvent* event) override;

signals:
    void runIdentified(const QString& runId);
    /// A simulation or execution ended (or the run stopped or failed).
    void runEnded(const QString& runId);
    /// The current run's log was (re)written.
    void runLogged(const QString& file);
    /// The project's earlier runs were read (earlierRuns()).
    void earlierRunsLoaded();

private:
    void buildUi();
    QWidget* buildOffsetGroup();
    void connectSession();
    void updateUi();
    void onRunStarted(const QString& runId);
    /// Scrolls the dock (when it scrolls) so that `from` to `to` are in view, `to` at least.
    void revealNextStep(QWidget* from, QWidget* to);
    void onStep(const QString& runId, const snapid::cell::RecoveryStep& step);
    void onIdentified(const QString& runId);
    void onHalted(const QString& runId, bool stopped, const QString& error, bool planJob);
    void showDecision(const RunRecord& run);
    void showPlan(const RunRecord& run);
    void clearViews();
    void refreshRunsList();
    /// The list's selection: this session's run (its decision and plan again) or an earlier one.
    void onRunSelected();
    void showLoggedRun(const LoggedRun& run);
    /// True while the list shows a run other than the current one (Simulate, Execute, Add wait).
    bool viewingOtherRun() const;
    /// Selects no row: the views show the current (live) run.
    void followCurrentRun();
    QString limitsText(const snapid::MotionPlan& plan) const;

    WorkflowContext& _context;
    WorkflowViews& _views;
    RunSession* _session = nullptr;

    QLabel* _cellLabel = nullptr;
    CheckedDoubleSpinBox* _dx = nullptr;
    CheckedDoubleSpinBox* _dtheta = nullptr;
    CheckedIntSpinBox* _seed = nullptr;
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
    QBoxLayout* _columns = nullptr; ///< three columns: one below the other or side by side
    QTimer _refresh;
};

} // namespace snapid::studio::run
