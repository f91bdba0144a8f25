// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/RetrainWorkflow.h"
#include "CoreMessageText.h"

#include "workflows/retrain/BackgroundJob.h"
#include "workflows/retrain/ModelRegistryPanel.h"
#include "workflows/retrain/CalibrationReport.h"
#include "workflows/retrain/RetrainReport.h"
#include "workflows/retrain/RetrainLog.h"
#include "workflows/retrain/RetrainReportPanel.h"
#include "workflows/retrain/TrainingSettingsPanel.h"

#include "workflows/WorkflowContext.h"

#include "CellSession.h"

#include "method/Dataset.h"
#include "method/Error.h"
#include "method/Evaluation.h"
#include "method/Phase.h"
#include "method/Trainer.h"

#include "treeeditor/TreeDiff.h"

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QCoreApplication>
#include <QInputDialog>
#include <QLineEdit>
#include <QLoggingCategory>
#include <QMenu>
#include <QMessageBox>
#include <QScrollArea>

Q_LOGGING_CATEGORY(lcRetrain, "snapid.studio.retrain")

namespace snapid::studio {

namespace {

QString trainingProgressText(const snapid::TrainingProgress& p) {
    return QCoreApplication::translate("snapid::studio::RetrainWorkflow",
                                       "Training the %1 tree: node %2 (%3 nodes done)")
        .arg(QString::fromUtf8(snapid::phaseKey(p.phase).data()))
        .arg(p.nodeId)
        .arg(p.nodesDone);
}

QString gateSummary(const snapid::project::AcceptanceGate& gate) {
    return QCoreApplication::translate("snapid::studio::RetrainWorkflow", "minimum %1, no node below %2")
        .arg(percentText(gate.minValidationSuccess), percentText(gate.nodeFloor));
}

} // namespace

/// One Retrain & Deploy (or Deploy edited model): what goes in, what comes out of the worker.
struct RetrainWorkflow::Run {
    QString source = QStringLiteral("trained");
    QString title;
    snapid::project::ProjectSettings settings;
    std::shared_ptr<const snapid::Dataset> training;
    std::string validationFolder;   ///< empty: cross-validation
    std::shared_ptr<snapid::Model> model; ///< the candidate (set by the worker when trained)
    std::string datasetDigest;
    CandidateCheck check;
};

void installRetrainWorkflow(WorkflowHost& host, WorkflowContext& context) {
    new RetrainWorkflow(host, context);
}

RetrainWorkflow::RetrainWorkflow(WorkflowHost& host, WorkflowContext& context)
    : QObject(host.window()), _host(host), _context(context) {
    setObjectName(QStringLiteral("retrainWorkflow"));
    _job = new BackgroundJob(this);
    connect(_job, &BackgroundJob::finished, this, &RetrainWorkflow::_onJobFinished);
    connect(_job, &BackgroundJob::progress, this, [this](const QString& text, int done, int total) {
        if (_job->name() == kSweepJob) _settingsPanel->setSweepProgress(text, done, total);
        else _reportPanel->setProgress(text, done, total);
    });
    _createDocks();
    _createActions();
    _connectPanels();
    connect(&_context, &WorkflowContext::projectChanged, this, &RetrainWorkflow::_onProjectChanged);
    // A campaign that finished (or any new dataset) makes Retrain & Deploy possible at once.
    connect(&_context, &WorkflowContext::datasetChanged, this, &RetrainWorkflow::_updateActions);
    // A deployed model never replaces the one a running trial uses: it waits for the cell.
    connect(&_context.cellSession(), &CellSession::busyChanged, this, [this](bool busy) {
        if (!busy && _reloadPending) _reloadWhenIdle();
    });
    connect(&_context, &WorkflowContext::modelEdited, this, &RetrainWorkflow::_setEditedModel);
    _retranslateUi();
    _onProjectChanged();
}

RetrainWorkflow::~RetrainWorkflow() = default;

void RetrainWorkflow::_createDocks() {
    _settingsPanel = new TrainingSettingsPanel;
    auto* scroll = new QScrollArea;
    scroll->setWidget(_settingsPanel);
    scroll->setWidgetResizable(true);
    _settingsDock = new QDockWidget(_host.window());
    _settingsDock->setObjectName(QStringLiteral("trainingSettings"));
    _settingsDock->setWidget(scroll);
    _host.addDock(_settingsDock, Qt::RightDockWidgetArea);
    _settingsDock->hide();

    _reportPanel = new RetrainReportPanel;
    _reportDock = new QDockWidget(_host.window());
    _reportDock->setObjectName(QStringLiteral("retrainReport"));
    _reportDock->setWidget(_reportPanel);
    _host.addDock(_reportDock, Qt::RightDockWidgetArea);
    _reportDock->hide();

    _registryPanel = new ModelRegistryPanel;
    _registryDock = new QDockWidget(_host.window());
    _registryDock->setObjectName(QStringLiteral("modelRegistry"));
    _registryDock->setWidget(_registryPanel);
    _host.addDock(_registryDock, Qt::BottomDockWidgetArea);
    _registryDock->hide();
}

void RetrainWorkflow::_createActions() {
    _retrainAction = new QAction(this);
    _retrainAction->setObjectName(QStringLiteral("retrainDeployAction"));
    _retrainAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    connect(_retrainAction, &QAction::triggered, this, &RetrainWorkflow::retrainAndDeploy);
    _deployEditedAction = new QAction(this);
    _deployEditedAction->setObjectName(QStringLiteral("deployEditedAction"));
    connect(_deployEditedAction, &QAction::triggered, this, &RetrainWorkflow::deployEditedModel);
    _cancelAction = new QAction(this);
    _cancelAction->setObjectName(QStringLiteral("cancelRetrainAction"));
    connect(_cancelAction, &QAction::triggered, this, &RetrainWorkflow::cancel);
    _registryAction = new QAction(this);
    _registryAction->setObjectName(QStringLiteral("modelRegistryAction"));
    _registryAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
    connect(_registryAction, &QAction::triggered, this, [this] {
        refreshRegistry();
        _registryDock->show();
        _registryDock->raise();
    });
    _settingsAction = new QAction(this);
    _settingsAction->setObjectName(QStringLiteral("trainingSettingsAction"));
    connect(_settingsAction, &QAction::triggered, this, [this] {
        _settingsDock->show();
        _settingsDock->raise();
    });

    if (QMenu* menu = _host.modelMenu()) {
        menu->addAction(_retrainAction);
        menu->addAction(_deployEditedAction);
        menu->addAction(_cancelAction);
        menu->addSeparator();
        menu->addAction(_settingsAction);
        menu->addAction(_registryAction);
    }
    // The toolbar button is placed by installWorkflows(), with the other workflows' in their order.
}

void RetrainWorkflow::_connectPanels() {
    connect(_settingsPanel, &TrainingSettingsPanel::settingsEdited, this, &RetrainWorkflow::_onSettingsEdited);
    connect(_settingsPanel, &TrainingSettingsPanel::recommendRequested, this, &RetrainWorkflow::recommendTSpan);
    connect(_settingsPanel, &TrainingSettingsPanel::recommendCancelRequested, this, &RetrainWorkflow::cancel);
    connect(_reportPanel, &RetrainReportPanel::cancelRequested, this, &RetrainWorkflow::cancel);
    connect(_registryPanel, &ModelRegistryPanel::rollbackRequested, this, &RetrainWorkflow::rollback);
    connect(_registryPanel, &ModelRegistryPanel::noteEdited, this, &RetrainWorkflow::setNote);
    connect(_registryPanel, &ModelRegistryPanel::deployEditedRequested, this, &RetrainWorkflow::deployEditedModel);
    connect(_registryPanel, &ModelRegistryPanel::setNoteRequested, this, [this](int version) {
        QString current;
        for (const RegistryVersion& v : _registryPanel->versions())
            if (v.version == version) current = QString::fromStdString(v.note);
        bool ok = false;
        const QString note = QInputDialog::getText(_host.window(), tr("Note of version %1").arg(version), tr("Note:"),
                                                   QLineEdit::Normal, current, &ok);
        if (ok) setNote(version, note);
    });
}

void RetrainWorkflow::_retranslateUi() {
    _settingsDock->setWindowTitle(tr("Training settings"));
    // No '&' in a dock title: a tabified dock's tab reads it as a mnemonic ("Retrain _De…").
    _reportDock->setWindowTitle(tr("Retrain and Deploy"));
    _registryDock->setWindowTitle(tr("Model registry"));
    _retrainAction->setText(tr("Retrain && &Deploy"));
    _deployEditedAction->setText(tr("Deploy &Edited Model"));
    _cancelAction->setText(tr("Cancel Training"));
    _registryAction->setText(tr("&Models…"));
    _settingsAction->setText(tr("Training &Settings…"));
    _updateActions(); // the tooltips, which say why an action is disabled
}

QString RetrainWorkflow::_retrainUnavailableReason() const {
    if (!_context.project()) return tr("open or create a project first (File menu)");
    const snapid::Dataset* dataset = _context.dataset();
    if (!dataset || dataset->trials.empty()) return tr("the project's dataset has no trials yet: collect some first (Collect Data)");
    if (_job->isRunning()) return tr("a training is running: wait for it or cancel it");
    return {};
}

bool RetrainWorkflow::isRunning() const {
    return _job->isRunning();
}

snapid::project::ProjectSettings RetrainWorkflow::settings() const {
    return _settingsPanel->settings();
}

// ---------------------------------------------------------------------------------------------
// the project

void RetrainWorkflow::_onProjectChanged() {
    _editedModel.reset();
    _lastCheck.reset();
    const snapid::project::Project* project = _context.project();
    _loadingSettings = true;
    if (project) {
        std::vector<std::string> problems;
        _settingsPanel->setSettings(snapid::project::loadProjectSettings(project->settings(), &problems));
        for (const std::string& problem : problems)
            qCWarning(lcRetrain, "%s: %s", project->file().string().c_str(), problem.c_str());
        QStringList choices;
        for (const std::string& name : project->datasetNames())
            if (name != project->activeDataset()) choices << QString::fromStdString(name);
        _settingsPanel->setValidationChoices(choices);
    } else {
        _settingsPanel->setSettings(snapid::project::ProjectSettings{});
        _settingsPanel->setValidationChoices({});
    }
    _loadingSettings = false;
    refreshRegistry();
    _updateActions();
}

void RetrainWorkflow::_onSettingsEdited() {
    snapid::project::Project* project = _context.project();
    if (_loadingSettings || !project) return;
    snapid::project::storeProjectSettings(project->settings(), _settingsPanel->settings());
    _context.saveProject();
}

void RetrainWorkflow::refreshRegistry() {
    const snapid::project::Project* project = _context.project();
    if (!project) {
        _registryPanel->setVersions({}, tr("No project is open."));
        return;
    }
    try {
        _registryPanel->setVersions(registry::versions(*project));
    } catch (const std::exception& e) {
        _registryPanel->setVersions({}, QString::fromStdString(e.what()));
        qCWarning(lcRetrain).noquote() << coreMessageText(e);
    }
}

void RetrainWorkflow::_updateActions() {
    const bool idle = !_job->isRunning();
    const QString unavailable = _retrainUnavailableReason();
    _retrainAction->setEnabled(unavailable.isEmpty());
    const QString what = tr("Train on the active dataset, validate, and deploy when the model passes the "
                            "acceptance gate (%1)")
                             .arg(_retrainAction->shortcut().toString(QKeySequence::NativeText));
    _retrainAction->setToolTip(unavailable.isEmpty() ? what : tr("Not available now: %1").arg(unavailable));
    _deployEditedAction->setEnabled(idle && _context.project() && _editedModel.has_value());
    _cancelAction->setEnabled(!idle);
    _registryPanel->setBusy(!idle);
    _registryPanel->setEditedModelAvailable(_editedModel.has_value() && _context.project());
    _settingsPanel->setSweepRunning(!idle && _job->name() == kSweepJob);
}

void RetrainWorkflow::_setEditedModel(const snapid::Model& model) {
    _editedModel = model;
    _updateActions();
}

std::optional<snapid::Dataset> RetrainWorkflow::_trainingData(QString* why) const {
    const snapid::Dataset* dataset = _context.dataset();
    if (!_context.project() || !dataset) {
        *why = tr("Open a project with an active dataset first.");
        return std::nullopt;
    }
    // The copy leaves out the excluded trials: training never sees them, validation neither.
    snapid::Dataset copy;
    copy.name = dataset->name;
    copy.created = dataset->created;
    copy.sampleRateHz = dataset->sampleRateHz;
    copy.frame = dataset->frame;
    copy.raw = dataset->raw;
    const QSet<QString>& excluded = _context.excludedTrials();
    for (const snapid::Trial& trial : dataset->trials)
        if (!excluded.contains(QString::fromStdString(trial.id))) copy.trials.push_back(trial);
    return copy;
}

// ---------------------------------------------------------------------------------------------
// Retrain & Deploy

bool RetrainWorkflow::retrainAndDeploy() {
    if (_job->isRunning()) return false;
    QString why;
    std::optional<snapid::Dataset> data = _trainingData(&why);
    if (!data) {
        _reportPanel->setStatus(why);
        qCWarning(lcRetrain).noquote() << tr("Retrain & Deploy: %1").arg(why);
        return false;
    }
    auto run = std::make_shared<Run>();
    run->settings = _settingsPanel->settings();
    run->title = tr("Trained on '%1' (%n trial(s))", nullptr, static_cast<int>(data->trials.size()))
                     .arg(QString::fromStdString(_context.project()->activeDataset()));
    run->training = std::make_shared<const snapid::Dataset>(std::move(*data));
    if (!run->settings.validationDataset.empty())
        run->validationFolder = _context.project()->datasetFolder(run->settings.validationDataset).string();
    // The settings the run uses are the project's from now on.
    snapid::project::storeProjectSettings(_context.project()->settings(), run->settings);
    _context.saveProject();
    return _startCheck(run);
}

bool RetrainWorkflow::deployEditedModel() {
    if (_job->isRunning() || !_editedModel) return false;
    QString why;
    std::optional<snapid::Dataset> data = _trainingData(&why);
    if (!data) {
        _reportPanel->setStatus(why);
        return false;
    }
    auto run = std::make_shared<Run>();
    run->source = QStringLiteral("edited");
    run->settings = _settingsPanel->settings();
    run->settings.training = _editedModel->settings; // its trees were grown with these
    run->title = tr("Edited model (tree editor)");
    run->model = std::make_shared<snapid::Model>(*_editedModel);
    run->training = std::make_shared<const snapid::Dataset>(std::move(*data));
    if (!run->settings.validationDataset.empty())
        run->validationFolder = _context.project()->datasetFolder(run->settings.validationDataset).string();
    return _startCheck(run);
}

bool RetrainWorkflow::_startCheck(std::shared_ptr<Run> run) {
    const bool train = run->model == nullptr;
    const bool started = _job->start(kRetrainJob, [run, train](BackgroundJob::Context& context) {
        std::optional<snapid::Dataset> validation;
        if (!run->validationFolder.empty()) {
            context.report(QCoreApplication::translate("snapid::studio::RetrainWorkflow", "Reading the validation dataset"), 0, 0);
            validation = snapid::loadDataset(run->validationFolder);
        }
        run->datasetDigest = snapid::datasetDigest(*run->training);
        snapid::TrainingControl control;
        control.cancel = &context.cancel();
        if (train) {
            control.onProgress = [&context](const snapid::TrainingProgress& p) {
                context.report(trainingProgressText(p), p.candidatesDone, p.candidatesTotal);
            };
            run->model = std::make_shared<snapid::Model>(snapid::trainModel(*run->training, run->settings.training, control));
        }
        if (context.cancel()) throw snapid::Cancelled();
        const QString validating = validation
            ? QCoreApplication::translate("snapid::studio::RetrainWorkflow", "Validating on '%1'")
                  .arg(QString::fromStdString(validation->name))
            : QCoreApplication::translate("snapid::studio::RetrainWorkflow", "Cross-validating");
        context.report(validating, 0, 0);
        auto fold = std::make_shared<QString>();
        control.onProgress = [&context, fold](const snapid::TrainingProgress& p) {
            context.report(*fold + QStringLiteral(": ") + trainingProgressText(p), p.candidatesDone, p.candidatesTotal);
        };
        run->check = registry::checkCandidate(*run->model, *run->training, validation ? &*validation : nullptr,
                                              run->settings.training, run->settings.gate, control,
                                              [&context, fold, validating](int f, int folds) {
                                                  *fold = QCoreApplication::translate("snapid::studio::RetrainWorkflow",
                                                                                      "Cross-validation fold %1 of %2")
                                                              .arg(f + 1)
                                                              .arg(folds);
                                                  context.report(*fold, f, folds);
                                              });
    });
    if (!started) return false;
    _run = std::move(run);
    _reportPanel->setRunning(true);
    _reportPanel->setProgress(train ? tr("Training…") : tr("Validating the edited model…"), 0, 0);
    _reportDock->show();
    _reportDock->raise();
    qCInfo(lcRetrain).noquote() << (train ? tr("Retrain & Deploy started") : tr("Deploy edited model started"));
    _updateActions();
    return true;
}

void RetrainWorkflow::cancel() {
    if (_job->isRunning()) {
        _job->cancel();
        qCInfo(lcRetrain).noquote() << tr("Cancelling %1").arg(_job->name());
    }
}

void RetrainWorkflow::_onJobFinished(const QString& name, bool cancelled, const QString& error) {
    if (name == kSweepJob) _finishSweep(cancelled, error);
    else _finishRun(cancelled, error);
    _updateActions();
}

void RetrainWorkflow::_finishRun(bool cancelled, const QString& error) {
    std::shared_ptr<Run> run = std::move(_run);
    _reportPanel->setRunning(false);
    if (cancelled) {
        _reportPanel->setStatus(tr("Cancelled: nothing was deployed."));
        qCInfo(lcRetrain).noquote() << tr("Retrain & Deploy cancelled: nothing was deployed");
        emit runFinished(QStringLiteral("cancelled"), 0);
        return;
    }
    if (!error.isEmpty() || !run || !run->model) {
        const QString text = error.isEmpty() ? tr("no model came out") : error;
        _reportPanel->setStatus(tr("Failed: %1").arg(text));
        qCWarning(lcRetrain).noquote() << tr("Retrain & Deploy failed: %1").arg(text);
        emit runFinished(QStringLiteral("failed"), 0);
        return;
    }
    _lastCheck = run->check;

    QStringList diff;
    const snapid::Model* deployed = _context.model();
    if (deployed) diff = snapid::widgets::diffText(snapid::widgets::diffModels(*deployed, *run->model));
    _reportPanel->setReportHtml(candidateReportHtml(run->check, {run->title, gateSummary(run->settings.gate)}, diff,
                                                    deployed != nullptr) +
                                calibrationReportHtml(*run->model));
    _reportDock->show();

    bool deploy = run->check.passed;
    if (!deploy) {
        QStringList reasons;
        for (const std::string& r : run->check.reasons) reasons << coreMessageText(r);
        _reportPanel->setStatus(tr("The model fails the acceptance gate."));
        QMessageBox box(QMessageBox::Warning, tr("Model below the acceptance gate"),
                        tr("The new model does not pass the acceptance gate (%1): validation success %2 (%3).")
                            .arg(gateSummary(run->settings.gate), percentText(run->check.successRate),
                                 QString::fromStdString(run->check.method)),
                        QMessageBox::Yes | QMessageBox::No, _host.window());
        box.setObjectName(QStringLiteral("gateQuestion"));
        box.setInformativeText(reasons.join(QLatin1Char('\n')));
        box.button(QMessageBox::Yes)->setText(tr("Deploy anyway"));
        box.button(QMessageBox::No)->setText(_context.model() ? tr("Keep the current model") : tr("Do not deploy"));
        box.setDefaultButton(QMessageBox::No);
        box.setEscapeButton(QMessageBox::No);
        deploy = box.exec() == QMessageBox::Yes;
        if (!deploy) {
            _reportPanel->setStatus(tr("Not deployed: the current model stays active."));
            qCInfo(lcRetrain).noquote() << tr("The new model fails the acceptance gate and was not deployed");
            emit runFinished(QStringLiteral("kept"), 0);
            return;
        }
    }
    if (!_deploy(*run)) emit runFinished(QStringLiteral("failed"), 0);
}

bool RetrainWorkflow::_deploy(const Run& run) {
    snapid::project::Project* project = _context.project();
    if (!project) return false;
    DeployInfo info;
    info.source = run.source.toStdString();
    info.datasetDigest = run.datasetDigest;
    info.settings = run.settings.training;
    info.gate = run.settings.gate;
    info.check = &run.check;
    if (!run.check.passed) info.note = tr("deployed below the acceptance gate").toStdString();
    int version = 0;
    try {
        version = registry::deploy(*project, *run.model, info);
    } catch (const std::exception& e) {
        _reportPanel->setStatus(tr("Deploying failed: %1").arg(coreMessageText(e)));
        qCWarning(lcRetrain).noquote() << tr("Deploying failed: %1").arg(coreMessageText(e));
        return false;
    }
    if (run.source == QLatin1String("edited")) _editedModel.reset();
    _reportPanel->setStatus(tr("Deployed as version %1 (validation success %2).")
                                .arg(version)
                                .arg(percentText(run.check.successRate)));
    qCInfo(lcRetrain).noquote() << tr("Deployed model version %1 (%2, validation success %3 % by %4)")
                                       .arg(version)
                                       .arg(modelSourceText(run.source.toStdString()))
                                       .arg(100.0 * run.check.successRate, 0, 'f', 1)
                                       .arg(coreMessageText(run.check.method));
    refreshRegistry();
    _reloadWhenIdle();
    emit modelDeployed(version);
    emit runFinished(QStringLiteral("deployed"), version);
    return true;
}

void RetrainWorkflow::_reloadWhenIdle() {
    if (_context.cellSession().isBusy()) {
        if (!_reloadPending)
            qCInfo(lcRetrain).noquote() << tr("A trial is running: the new model takes over when it has finished");
        _reloadPending = true;
        return;
    }
    _reloadPending = false;
    _context.reloadModel();
}

// ---------------------------------------------------------------------------------------------
// the registry

bool RetrainWorkflow::rollback(int version) {
    snapid::project::Project* project = _context.project();
    if (!project || _job->isRunning()) return false;
    const auto answer = QMessageBox::question(_host.window(), tr("Rollback"),
                                              tr("Make model version %1 the active model again?").arg(version),
                                              QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer != QMessageBox::Yes) return false;
    try {
        registry::activate(*project, version);
    } catch (const std::exception& e) {
        qCWarning(lcRetrain).noquote() << tr("Rollback to version %1 failed: %2").arg(version).arg(coreMessageText(e));
        _registryPanel->setVersions(_registryPanel->versions(), QString::fromStdString(e.what()));
        return false;
    }
    qCInfo(lcRetrain).noquote() << tr("Rolled back: model version %1 is active").arg(version);
    refreshRegistry();
    _reloadWhenIdle();
    emit modelActivated(version);
    return true;
}

bool RetrainWorkflow::setNote(int version, const QString& note) {
    snapid::project::Project* project = _context.project();
    if (!project) return false;
    try {
        registry::setNote(*project, version, note.toStdString());
    } catch (const std::exception& e) {
        qCWarning(lcRetrain).noquote() << tr("Setting the note of version %1 failed: %2").arg(version).arg(coreMessageText(e));
        refreshRegistry();
        return false;
    }
    refreshRegistry();
    return true;
}

} // namespace snapid::studio
