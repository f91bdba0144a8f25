// SPDX-License-Identifier: Apache-2.0
// The Studio's retrain-and-deploy workflow: the training-settings panel, Retrain & Deploy (train
// in the background, validate, report, gate, deploy through the model registry), the registry
// dock (rollback, notes) and deploying the tree editor's edited model through the same path.
#pragma once

#include "workflows/retrain/RegistryAdapter.h"
#include "project/ProjectSettings.h"

#include "method/Model.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QAction;
class QDockWidget;

namespace snapid::studio {

class BackgroundJob;
class ModelRegistryPanel;
class RetrainReportPanel;
class TrainingSettingsPanel;
class WorkflowContext;
class WorkflowHost;

/// Adds the workflow's actions to the Model menu and its docks to the window.
void installRetrainWorkflow(WorkflowHost& host, WorkflowContext& context);

/// The workflow's controller (objectName "retrainWorkflow", a child of the host's window).
class RetrainWorkflow : public QObject {
    Q_OBJECT
public:
    RetrainWorkflow(WorkflowHost& host, WorkflowContext& context);
    ~RetrainWorkflow() override;

    bool isRunning() const;
    /// The project's retrain settings as the panel shows them.
    snapid::project::ProjectSettings settings() const;
    /// The last validated candidate (trained or edited), if any.
    const std::optional<CandidateCheck>& lastCheck() const { return _lastCheck; }
    /// True while a deployed model waits for the cell to finish its trial.
    bool isReloadPending() const { return _reloadPending; }

    TrainingSettingsPanel* settingsPanel() const { return _settingsPanel; }
    ModelRegistryPanel* registryPanel() const { return _registryPanel; }
    RetrainReportPanel* reportPanel() const { return _reportPanel; }

public slots:
    /// Trains on the active dataset (excluded trials left out), validates, reports, and deploys
    /// through the gate (asking when it fails). False when it cannot start.
    bool retrainAndDeploy();
    /// Validates the tree editor's edited model and deploys it through the gate (source "edited").
    bool deployEditedModel();
    /// Runs the t_span sweep and shows its recommendation in the settings panel.
    bool recommendTSpan();
    /// Cancels the running training, validation or sweep (nothing is deployed).
    void cancel();
    /// Asks, then makes `version` the active model.
    bool rollback(int version);
    bool setNote(int version, const QString& note);
    /// Reads the registry again into the dock.
    void refreshRegistry();

signals:
    /// A Retrain & Deploy or Deploy edited model ended: "deployed" (`version` set), "kept" (the
    /// user kept the current model), "cancelled" or "failed".
    void runFinished(const QString& outcome, int version);
    /// A sweep ended: the recommendation, when one was found.
    void sweepFinished(bool recommended, double tSpanSeconds);
    void modelDeployed(int version);
    void modelActivated(int version);

private:
    // The background jobs' names (BackgroundJob::name()).
    static inline const QString kRetrainJob = QStringLiteral("retrain");
    static inline const QString kSweepJob = QStringLiteral("sweep");

    // RetrainWorkflow.cpp: the docks, the project, Retrain & Deploy, the registry;
    // RetrainSweep.cpp: Recommend t_span.
    struct Run;
    void _createDocks();
    void _createActions();
    void _connectPanels();
    void _onProjectChanged();
    void _onSettingsEdited();
    void _onJobFinished(const QString& name, bool cancelled, const QString& error);
    void _finishRun(bool cancelled, const QString& error);
    void _finishSweep(bool cancelled, const QString& error);
    bool _startCheck(std::shared_ptr<Run> run);
    bool _deploy(const Run& run);
    void _reloadWhenIdle();
    void _updateActions();
    /// Why Retrain & Deploy cannot start now (shown in its tooltip), or empty when it can.
    QString _retrainUnavailableReason() const;
    void _setEditedModel(const snapid::Model& model);
    std::optional<snapid::Dataset> _trainingData(QString* why) const;
    void _retranslateUi();

    WorkflowHost& _host;
    WorkflowContext& _context;
    BackgroundJob* _job = nullptr;
    std::shared_ptr<Run> _run;
    struct Sweep;
    std::shared_ptr<Sweep> _sweep;
    std::optional<CandidateCheck> _lastCheck;
    std::optional<snapid::Model> _editedModel;
    bool _reloadPending = false;
    bool _loadingSettings = false;

    TrainingSettingsPanel* _settingsPanel = nullptr;
    ModelRegistryPanel* _registryPanel = nullptr;
    RetrainReportPanel* _reportPanel = nullptr;
    QDockWidget* _settingsDock = nullptr;
    QDockWidget* _registryDock = nullptr;
    QDockWidget* _reportDock = nullptr;
    QAction* _retrainAction = nullptr;
    QAction* _deployEditedAction = nullptr;
    QAction* _registryAction = nullptr;
    QAction* _settingsAction = nullptr;
    QAction* _cancelAction = nullptr;
};

} // namespace snapid::studio
