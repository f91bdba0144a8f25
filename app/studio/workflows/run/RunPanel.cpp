#include "workflows/run/RunPanel.h"

#include "workflows/run/PlanGuard.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "ViewDock.h"
#include "workflows/collection/TaughtStartArm.h"

#include "cell/SafetyLimits.h"
#include "cell/StateRule.h"
#include "cell/VirtualCell.h"
#include "method/Error.h"
#include "method/State.h"

#ifdef SNAPID_HAVE_PARTVIEWER
#include "partviewer/PartViewerWidget.h"
#endif
#ifdef SNAPID_HAVE_TREEEDITOR
#include "treeeditor/TreeEditorWidget.h"
#endif
#ifdef SNAPID_HAVE_SCORESCATTER
#include "scorescatter/ScoreScatterWidget.h"
#endif

#include <QDateTime>
#include <QSet>
#include <QSignalBlocker>
#include <QtConcurrent/QtConcurrentRun>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <Eigen/Geometry>

#include <cmath>

Q_LOGGING_CATEGORY(lcRun, "snapid.studio.run")

namespace snapid::studio::run {

namespace {

const QString kInsertionJob = QStringLiteral("run: insertion");
const QString kSimulateJob = QStringLiteral("run: simulate");
const QString kExecuteJob = QStringLiteral("run: execute");

/// A motion's job name as the user knows the command.
QString motionName(const QString& job) {
    if (job == QLatin1String("trial")) return RunPanel::tr("Run One Trial");
    if (job == kInsertionJob) return RunPanel::tr("a new insertion");
    return job;
}

/// An earlier session's run status for the list: a run logged as running was interrupted.
QString loggedStatusText(const LoggedRun& run) { return run.interrupted() ? RunPanel::tr("interrupted") : run.status; }

QString stateWords(int state) { return QString::fromStdString(snapid::stateDescription(state)); }

/// The banner: "State 7: dx > 0, dθz < 0 — p 0.93" (the decision's calibrated probability when
/// the model is self-calibrated), with how probing or uncertainty decided.
QString decisionText(int state, double probability, bool probed, int assemblyState, bool uncertain) {
    QString text = RunPanel::tr("State %1: %2 — p %3").arg(state).arg(stateWords(state)).arg(probability, 0, 'f', 2);
    if (probed) text += RunPanel::tr(" (from probing; the assembly tree said %1)").arg(assemblyState);
    else if (uncertain) text += RunPanel::tr(" (uncertain)");
    return text;
}

QString bannerStyle(int state) {
    return state == snapid::kSuccessState ? QStringLiteral("background:#d8f0d8; font-weight:bold;")
                                          : QStringLiteral("background:#f6e0c8; font-weight:bold;");
}

QStringList numbered(const QStringList& lines) {
    QStringList out;
    for (int i = 0; i < lines.size(); ++i) out << QStringLiteral("%1. %2").arg(i + 1).arg(lines[i]);
    return out;
}

QStringList planDescriptions(const snapid::MotionPlan& plan) {
    QStringList lines;
    for (const auto& s : plan.steps) lines << QString::fromStdString(s.description);
    return lines;
}

/// The list item's data: which run a row is.
constexpr int kRunIdRole = Qt::UserRole;
constexpr int kEarlierRole = Qt::UserRole + 1;

/// The plan's tool path in the task frame from `start` (the pose at the decision).
std::vector<snapid::cell::TaskPose> planPath(const snapid::cell::TaskPose& start, const snapid::MotionPlan& plan) {
    std::vector<snapid::cell::TaskPose> path{start};
    snapid::cell::TaskPose pose = start;
    for (const auto& s : plan.steps) {
        pose.position_mm += Eigen::Vector3d(s.dx_mm, s.dy_mm, s.dz_mm);
        pose.rotation = Eigen::AngleAxisd(s.dthetaZ_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                        pose.rotation;
        path.push_back(pose);
    }
    return path;
}

template <class W>
W* viewOf(MainWindow& window, const char* dockName) {
    ViewDock* dock = window.dock(QString::fromLatin1(dockName));
    return dock ? dock->findChild<W*>() : nullptr;
}

} // namespace

RunPanel::RunPanel(MainWindow& window, QWidget* parent) : QWidget(parent), _window(window) {
    setObjectName(QStringLiteral("runPanelContent"));
    auto* layout = new QVBoxLayout(this);

    auto* offsetBox = new QGroupBox(this);
    offsetBox->setObjectName(QStringLiteral("runOffsetGroup"));
    auto* form = new QFormLayout(offsetBox);
    _cellLabel = new QLabel(offsetBox);
    _cellLabel->setObjectName(QStringLiteral("runCellLabel"));
    _cellLabel->setWordWrap(true);
    form->addRow(_cellLabel);
    _dx = new QDoubleSpinBox(offsetBox);
    _dx->setObjectName(QStringLiteral("runDxSpin"));
    _dx->setRange(-4.0, 4.0);
    _dx->setSingleStep(0.25);
    _dx->setDecimals(2);
    _dx->setSuffix(QStringLiteral(" mm"));
    _dtheta = new QDoubleSpinBox(offsetBox);
    _dtheta->setObjectName(QStringLiteral("runDthetaSpin"));
    _dtheta->setRange(-4.0, 4.0);
    _dtheta->setSingleStep(0.25);
    _dtheta->setDecimals(2);
    _dtheta->setSuffix(QStringLiteral(" °"));
    _seed = new QSpinBox(offsetBox);
    _seed->setObjectName(QStringLiteral("runSeedSpin"));
    _seed->setRange(1, 1000000);
    form->addRow(QStringLiteral("dx"), _dx);
    form->addRow(QStringLiteral("dθz"), _dtheta);
    form->addRow(tr("seed"), _seed);
    layout->addWidget(offsetBox);

    _run = new QPushButton(this);
    _run->setObjectName(QStringLiteral("runInsertionButton"));
    connect(_run, &QPushButton::clicked, this, &RunPanel::runInsertion);
    layout->addWidget(_run);
    _hint = new QLabel(this);
    _hint->setObjectName(QStringLiteral("runHintLabel"));
    _hint->setWordWrap(true);
    layout->addWidget(_hint);

    _banner = new QLabel(this);
    _banner->setObjectName(QStringLiteral("decisionBanner"));
    _banner->setWordWrap(true);
    _banner->setMinimumHeight(40);
    _banner->setAlignment(Qt::AlignCenter);
    layout->addWidget(_banner);

    _steps = new QListWidget(this);
    _steps->setObjectName(QStringLiteral("runStepsList"));
    _steps->setMaximumHeight(120);
    layout->addWidget(_steps);

    _plan = new QListWidget(this);
    _plan->setObjectName(QStringLiteral("planList"));
    _plan->setMaximumHeight(90);
    layout->addWidget(_plan);

    auto* buttons = new QHBoxLayout;
    _simulate = new QPushButton(this);
    _simulate->setObjectName(QStringLiteral("simulateButton"));
    connect(_simulate, &QPushButton::clicked, this, &RunPanel::simulate);
    _execute = new QPushButton(this);
    _execute->setObjectName(QStringLiteral("executeButton"));
    connect(_execute, &QPushButton::clicked, this, &RunPanel::execute);
    buttons->addWidget(_simulate);
    buttons->addWidget(_execute);
    layout->addLayout(buttons);
    _outcome = new QLabel(this);
    _outcome->setObjectName(QStringLiteral("runOutcomeLabel"));
    _outcome->setWordWrap(true);
    layout->addWidget(_outcome);

    _runsList = new QListWidget(this);
    _runsList->setObjectName(QStringLiteral("runsList"));
    connect(_runsList, &QListWidget::currentRowChanged, this, &RunPanel::onRunSelected);
    layout->addWidget(_runsList, 1);
    _add = new QPushButton(this);
    _add->setObjectName(QStringLiteral("addToDatasetButton"));
    connect(_add, &QPushButton::clicked, this, &RunPanel::addToDataset);
    layout->addWidget(_add);

    QSettings settings;
    settings.beginGroup(QStringLiteral("workflows/run"));
    _dx->setValue(settings.value(QStringLiteral("dx_mm"), 1.5).toDouble());
    _dtheta->setValue(settings.value(QStringLiteral("dtheta_z_deg"), -1.5).toDouble());
    _seed->setValue(settings.value(QStringLiteral("seed"), 1).toInt());
    settings.endGroup();

    CellSession& cell = _window.cellSession();
    connect(&cell, &CellSession::jobFinished, this, &RunPanel::onJobFinished);
    connect(&cell, &CellSession::busyChanged, this, &RunPanel::updateUi);
    connect(&cell, &CellSession::cellOpened, this, [this] {
        discardPendingPlans(tr("the cell was opened again"));
        updateUi();
    });
    connect(&cell, &CellSession::motionStarted, this, [this](const QString& job) {
        if (job != kSimulateJob && job != kExecuteJob) discardPendingPlans(tr("the arm moved (%1)").arg(motionName(job)));
    });
    _logWriter.setMaxThreadCount(1);
    connect(&_earlierScan, &QFutureWatcher<LoggedRuns>::finished, this, [this] {
        LoggedRuns found = _earlierScan.result();
        if (!_window.project() || found.projectFolder != _window.project()->folder()) return; // another project's
        for (const QString& error : found.errors) qCWarning(lcRun, "Run log skipped: %s", qPrintable(error));
        _earlier = std::move(found.runs);
        refreshRunsList();
        emit earlierRunsLoaded();
    });
    connect(&_window, &MainWindow::projectChanged, this, [this] {
        _runs.clear();
        _earlier.clear();
        clearViews();
        refreshRunsList();
        readEarlierRuns();
        updateUi();
    });
    // The model may be deployed at any time: the Run button's state follows it.
    _refresh.setInterval(500);
    connect(&_refresh, &QTimer::timeout, this, &RunPanel::updateUi);
    _refresh.start();
    _replayTimer.setInterval(33);
    connect(&_replayTimer, &QTimer::timeout, this, &RunPanel::onReplayTick);
    retranslateUi();
    refreshRunsList();
}

RunPanel::~RunPanel() {
    _replicaCancel = true;
    if (_replica) _replica->wait();
    _logWriter.waitForDone(); // the last log lands on disk
    _earlierScan.waitForFinished();
    QSettings settings;
    settings.beginGroup(QStringLiteral("workflows/run"));
    settings.setValue(QStringLiteral("dx_mm"), _dx->value());
    settings.setValue(QStringLiteral("dtheta_z_deg"), _dtheta->value());
    settings.setValue(QStringLiteral("seed"), _seed->value());
}

void RunPanel::retranslateUi() {
    static_cast<QGroupBox*>(_dx->parentWidget())->setTitle(tr("Offset"));
    _run->setText(tr("Run insertion"));
    _simulate->setText(tr("Simulate"));
    _execute->setText(tr("Execute…"));
    _add->setText(tr("Add to dataset"));
    _simulate->setToolTip(tr("Run the recovery plan on the virtual cell and say whether it seats the part there"));
    _execute->setToolTip(tr("Run the recovery plan on the cell through the safety envelope (asks first)"));
    _add->setToolTip(tr("Append the run's recorded insertion to the active dataset, labelled by the offset's sign rule"));
    if (_banner->text().isEmpty()) _banner->setText(tr("No decision yet"));
    updateUi();
}

QString RunPanel::bannerText() const { return _banner->text(); }

QString RunPanel::runBlocker() const {
    if (!_window.project()) return tr("No project: open or create one first.");
    if (!_window.model()) return tr("No model: train and deploy one (Model ▸ Retrain & Deploy) first.");
    CellSession& cell = _window.cellSession();
    if (cell.isConnecting()) return tr("The cell is connecting.");
    if (cell.kind() == CellSession::Kind::Ur3 && !cell.robotConnected()) return tr("The cell is not connected.");
    if (cell.isBusy() || _busyHere) return tr("The cell is busy.");
    if (cell.needsUser()) return tr("The safety stop needs the user's acknowledgement.");
    return {};
}

void RunPanel::updateUi() {
    const bool virtualCell = _window.cellSession().kind() == CellSession::Kind::Virtual;
    const StartPoseShift shift = _window.project() ? taughtStartPoseShift(*_window.project()) : StartPoseShift{};
    _cellLabel->setText((virtualCell ? tr("On the virtual cell: the commanded start-pose offset.")
                                     : tr("On %1: the offset as fixtured (used to label the run and to simulate it).")
                                           .arg(_window.cellSession().robotName())) +
                        (shift.isNominal() ? QString() : QLatin1Char(' ') + tr("Start pose taught in the collection wizard: %1.")
                                                                             .arg(startPoseShiftText(shift))));
    _seed->setEnabled(virtualCell);
    const QString blocker = runBlocker();
    _run->setEnabled(blocker.isEmpty());
    _run->setToolTip(blocker.isEmpty() ? tr("Insert at the offset, stop at t_span and identify (Ctrl+Shift+I)") : blocker);
    _hint->setText(blocker);
    _hint->setVisible(!blocker.isEmpty() && !_busyHere && !_window.cellSession().isBusy());

    const RunRecord* run = viewingOtherRun() ? nullptr : currentRun();
    const bool idle = !_busyHere && !_window.cellSession().isBusy();
    const QString planWhyNot = planBlocker();
    const bool planReady = run && planWhyNot.isEmpty();
    _simulate->setEnabled(idle && planReady);
    _execute->setEnabled(idle && planReady && !_window.cellSession().needsUser());
    _simulate->setToolTip(planWhyNot);
    _execute->setToolTip(planWhyNot);
    const bool addable = run && run->addedAsTrial.isEmpty() && runAsTrial(*run, "x").has_value() &&
                         _window.project() && !_window.project()->activeDataset().empty();
    _add->setEnabled(idle && addable);
}

bool RunPanel::runInsertion() {
    const QString blocker = runBlocker();
    if (!blocker.isEmpty()) {
        _hint->setText(blocker);
        _hint->setVisible(true);
        return false;
    }
    // The model as deployed now: a deploy during the run is picked up by the next one.
    _runModel = std::make_shared<const snapid::Model>(*_window.model());
    CellSession& cell = _window.cellSession();
    RunRecord run;
    run.id = nextRunId(_window.project()->folder());
    for (const auto& r : _runs)
        if (r.id >= run.id) run.id = QStringLiteral("r%1").arg(r.id.mid(1).toInt() + 1, 4, 10, QLatin1Char('0'));
    run.started = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    run.cell = cell.kind() == CellSession::Kind::Virtual ? QStringLiteral("virtual") : cell.robotName();
    run.modelVersion = QString::fromStdString(_window.project()->activeModel());
    run.offset.dx_mm = _dx->value();
    run.offset.dtheta_z_deg = _dtheta->value();
    run.seed = static_cast<std::uint64_t>(_seed->value());
    // The start pose the collection wizard taught, so a run starts where the model's trials did.
    run.startPoseShift = taughtStartPoseShift(*_window.project());

    const auto model = _runModel;
    const auto settings = _settings;
    const auto offset = cell.kind() == CellSession::Kind::Virtual ? run.offset : snapid::cell::PoseOffset{};
    const auto seed = run.seed;
    const auto shift = run.startPoseShift;
    const QString id = run.id;
    QPointer<RunPanel> self(this);
    const auto onStep = stepReporter(id);
    const bool started = cell.runJob(kInsertionJob, [self, id, model, settings, offset, seed, shift, onStep](
                                                        const snapid::cell::CellDevices& devices,
                                                        const std::atomic<bool>& cancel) {
        TaughtStartArm arm(devices.arm, shift);
        const snapid::cell::CellDevices taught{arm, devices.sensor, devices.fixture};
        const auto insertion = snapid::cell::identifyInsertion(taught, *model, offset, seed, settings, onStep, &cancel);
        const auto tcp = devices.arm.tcpPose();
        if (self)
            QMetaObject::invokeMethod(self, [self, id, insertion, tcp] {
                if (self) self->onIdentified(id, insertion, tcp);
            }, Qt::QueuedConnection);
    });
    if (!started) {
        _hint->setText(tr("The cell is busy."));
        return false;
    }
    _busyHere = true;
    cell.setDisplayedOffset(offset);
    for (ViewDock* d : _window.docks()) d->liveTrialStarted();
    _runs.push_back(run);
    followCurrentRun();
    clearViews();
    _banner->setText(tr("Inserting at dx %1 mm, dθz %2° …").arg(run.offset.dx_mm, 0, 'f', 2).arg(run.offset.dtheta_z_deg, 0, 'f', 2));
    log(_runs.back());
    refreshRunsList();
    updateUi();
    qCInfo(lcRun, "Run %s: insertion at dx %.2f mm, dtheta_z %.2f deg (model %s)", qPrintable(run.id), run.offset.dx_mm,
           run.offset.dtheta_z_deg, qPrintable(run.modelVersion));
    return true;
}

void RunPanel::onStep(const QString& runId, const snapid::cell::RecoveryStep& step) {
    RunRecord* run = findRun(runId);
    if (run) run->progress.push_back(step);
    if (run != currentRun() || viewingOtherRun()) return;
    _steps->addItem(QStringLiteral("%1  %2").arg(step.time_s, 6, 'f', 2).arg(QString::fromStdString(step.description)));
    _steps->scrollToBottom();
    if (step.kind == snapid::cell::RecoveryStepKind::Identify && step.state && step.uncertain && _runModel &&
        _settings.probeWhenUncertain && _runModel->hasProbing())
        _banner->setText(tr("State %1? The assembly tree is uncertain — probing …").arg(*step.state));
}

void RunPanel::onIdentified(const QString& runId, const snapid::cell::IdentifiedInsertion& insertion,
                            const snapid::cell::TaskPose& tcp) {
    RunRecord* run = findRun(runId);
    if (!run) return;
    if (run == currentRun()) followCurrentRun(); // the live run's decision takes the views over
    run->insertion = insertion;
    run->decisionPose = tcp;
    run->status = RunStatus::Identified;
    try {
        run->plan = snapid::planRecovery(insertion.decision.state,
                                         snapid::cell::plannedInsertedDepth_mm(insertion, _settings.recovery),
                                         _settings.recovery);
    } catch (const std::exception& e) {
        run->status = RunStatus::Failed;
        run->message = QString::fromStdString(e.what());
    }
    showDecision(*run);
    showPlan(*run);
    log(*run);
    refreshRunsList();
    emit runIdentified(runId);
}

void RunPanel::showDecision(const RunRecord& run) {
    const snapid::Decision& d = run.insertion->decision;
    _banner->setText(decisionText(d.state, decisionProbability(d), d.probed, d.assemblyState, d.uncertain));
    _banner->setStyleSheet(bannerStyle(d.state));
#ifdef SNAPID_HAVE_TREEEDITOR
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->setDecision(d, _settings.identify);
#endif
#ifdef SNAPID_HAVE_SCORESCATTER
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) {
        snapid::Trial trial;
        trial.id = run.id.toStdString();
        trial.phases = run.insertion->phases;
        scatter->setCurrentTrial(trial);
    }
#endif
}

void RunPanel::showPlan(const RunRecord& run) {
    _plan->clear();
    if (!run.plan) return;
    _plan->addItems(numbered(planDescriptions(*run.plan)));
#ifdef SNAPID_HAVE_PARTVIEWER
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer"))
        viewer->setRecoveryPath(planPath(run.decisionPose, *run.plan));
#endif
    _outcome->setText(tr("Plan for state %1: Simulate to try it on the virtual cell, Execute to run it on the cell.")
                          .arg(run.plan->state));
}

void RunPanel::clearViews() {
    _steps->clear();
    _plan->clear();
    _outcome->clear();
    _banner->setStyleSheet({});
    _banner->setText(tr("No decision yet"));
#ifdef SNAPID_HAVE_TREEEDITOR
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->clearDecision();
#endif
#ifdef SNAPID_HAVE_SCORESCATTER
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) scatter->clearCurrentTrial();
#endif
#ifdef SNAPID_HAVE_PARTVIEWER
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer"))
        viewer->setRecoveryPath({});
#endif
}

QString RunPanel::planText(const snapid::MotionPlan& plan) const { return numbered(planDescriptions(plan)).join(QLatin1Char('\n')); }

QString RunPanel::limitsText() const {
    QStringList lines;
    for (const auto& l : snapid::cell::safetyLimitsTable(_window.cellSession().safetyLimits()))
        lines << QStringLiteral("%1 = %2 %3").arg(QString::fromStdString(l.key)).arg(l.value).arg(QString::fromStdString(l.unit));
    return lines.join(QLatin1Char('\n'));
}

QString RunPanel::stopMessage() const {
    // The Studio's Stop latches with its reason ("Stop pressed", "closed during a motion", SIGTERM).
    const auto stop = _window.cellSession().safetyStop();
    return stop ? QString::fromStdString(stop->reason) : tr("stopped by the user");
}

QString RunPanel::planBlocker() const {
    const RunRecord* run = currentRun();
    if (!run || !run->plan) return tr("No plan: run an insertion first.");
    if (run->status == RunStatus::Discarded) return run->message;
    if (run->status != RunStatus::Identified) return tr("Run %1's plan has been carried out (%2).").arg(run->id, runStatusKey(run->status));
    return {};
}

void RunPanel::discardPendingPlans(const QString& why) {
    for (RunRecord& run : _runs) {
        if (run.status != RunStatus::Identified || !run.plan) continue;
        run.status = RunStatus::Discarded;
        run.message = tr("Run %1's plan was discarded: %2 after the decision, so the plan would not start where it was "
                         "made. Run a new insertion.").arg(run.id, why);
        qCInfo(lcRun, "%s", qPrintable(run.message));
        if (&run == currentRun()) _outcome->setText(run.message);
        log(run);
    }
    refreshRunsList();
    updateUi();
}

void RunPanel::onPlanRefused(const QString& runId, const QString& reason) {
    RunRecord* run = findRun(runId);
    if (!run) return;
    run->status = RunStatus::Discarded;
    run->message = reason;
    qCWarning(lcRun, "Run %s: %s", qPrintable(runId), qPrintable(reason));
    _outcome->setText(reason);
    log(*run);
    refreshRunsList();
    updateUi();
}

bool RunPanel::simulate() {
    RunRecord* run = currentRun() ? &_runs.back() : nullptr;
    if (run && run->status == RunStatus::Discarded) _outcome->setText(run->message);
    if (!run || !run->plan || run->status != RunStatus::Identified || _busyHere) return false;
    CellSession& cell = _window.cellSession();
    if (cell.kind() != CellSession::Kind::Virtual) return simulateOnReplica(*run);
    // The session's cell is the virtual cell: the plan runs on it, paced, and the views follow.
    if (!startPlanJob(kSimulateJob, *run, true)) return false;
    _outcome->setText(tr("Simulating the plan on the virtual cell …"));
    updateUi();
    return true;
}

std::function<void(const snapid::cell::RecoveryStep&)> RunPanel::stepReporter(const QString& runId) {
    QPointer<RunPanel> self(this);
    return [self, runId](const snapid::cell::RecoveryStep& step) {
        if (self) QMetaObject::invokeMethod(self, [self, runId, step] { if (self) self->onStep(runId, step); }, Qt::QueuedConnection);
    };
}

bool RunPanel::startPlanJob(const QString& jobName, const RunRecord& run, bool simulation) {
    const auto plan = *run.plan;
    const auto origin = run.insertion->origin;
    const auto settings = _settings;
    const auto shift = run.startPoseShift;
    const auto decisionPose = run.decisionPose;
    const QString id = run.id;
    QPointer<RunPanel> self(this);
    const auto onStep = stepReporter(id);
    const bool started = _window.cellSession().runJob(jobName, [self, id, plan, origin, settings, simulation, shift, decisionPose,
                                                                onStep](const snapid::cell::CellDevices& devices,
                                                                        const std::atomic<bool>& cancel) {
        // Where the arm is now, on the thread that moves it: nothing else can move it before the plan.
        const QString refusal = planPoseRefusal(id, decisionPose, devices.arm.tcpPose());
        if (!refusal.isEmpty()) {
            if (self) QMetaObject::invokeMethod(self, [self, id, refusal] { if (self) self->onPlanRefused(id, refusal); },
                                                Qt::QueuedConnection);
            return;
        }
        TaughtStartArm arm(devices.arm, shift);
        const snapid::cell::CellDevices taught{arm, devices.sensor, devices.fixture};
        const auto done = executeUntilStopped(taught, plan, origin, settings, onStep, cancel);
        if (self)
            QMetaObject::invokeMethod(self, [self, id, simulation, done] { if (self) self->onPlanDone(id, true, simulation, done); },
                                      Qt::QueuedConnection);
    });
    if (started) _busyHere = true;
    return started;
}

bool RunPanel::simulateOnReplica(RunRecord& run) {
    // A real cell: the plan runs on a fast virtual cell of its own, then is replayed in the viewer.
    // It starts from the offset as fixtured when that lies in the identified state's direction,
    // else from one that does: a plan cannot be judged on a replica in another state.
    snapid::cell::PoseOffset offset = run.offset;
    const snapid::cell::StateDeadZone dead;
    auto direction = [](double value, double deadZone) { return std::abs(value) < deadZone ? 0 : (value > 0 ? 1 : -1); };
    const int state = run.plan->state;
    if (direction(offset.dx_mm, dead.dx_mm) != snapid::stateDxSign(state) ||
        direction(offset.dtheta_z_deg, dead.dtheta_z_deg) != snapid::stateDthetaSign(state)) {
        offset.dx_mm = 1.5 * snapid::stateDxSign(state);
        offset.dtheta_z_deg = 1.5 * snapid::stateDthetaSign(state);
        qCInfo(lcRun, "Run %s: the offset as fixtured (dx %.2f mm, dtheta_z %.2f deg) is not in state %d's direction; "
                      "the replica starts at dx %.2f mm, dtheta_z %.2f deg",
               qPrintable(run.id), run.offset.dx_mm, run.offset.dtheta_z_deg, state, offset.dx_mm, offset.dtheta_z_deg);
    }
    const auto plan = *run.plan;
    const double depth = snapid::cell::plannedInsertedDepth_mm(*run.insertion, _settings.recovery);
    const auto settings = _settings;
    const QString id = run.id;
    const std::uint64_t seed = run.seed;
    _replicaCancel = false;
    QPointer<RunPanel> self(this);
    _replica = QThread::create([self, this, id, plan, depth, settings, offset, seed] {
        snapid::cell::VirtualCell replica;
        std::vector<ReplayFrame> frames;
        int count = 0;
        const auto subscription = replica.sensor().subscribe([&](const snapid::cell::SensorSample& s) {
            if (count++ % 3 != 0) return;
            ReplayFrame f;
            f.t_s = s.t_s;
            replica.inspect([&](const snapid::cell::VirtualCellWorld& w) {
                f.q = w.jointAngles();
                f.tcp = w.tcpPose();
                return 0;
            });
            frames.push_back(f);
        });
        snapid::cell::PlanExecution done;
        QString error;
        try {
            const auto origin =
                snapid::cell::reachInsertionDepth(replica.devices(), offset, seed, depth, settings, &_replicaCancel);
            frames.clear();
            done = snapid::cell::executeRecoveryPlan(replica.devices(), plan, origin, settings, {}, &_replicaCancel);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
            done.end = snapid::cell::PlanExecution::End::Stopped;
        }
        replica.sensor().unsubscribe(subscription);
        if (self)
            QMetaObject::invokeMethod(self, [self, id, done, frames = std::move(frames), error]() mutable {
                if (!self) return;
                if (!error.isEmpty()) qCWarning(lcRun, "Run %s: simulation failed: %s", qPrintable(id), qPrintable(error));
                self->startReplay(std::move(frames));
                self->onPlanDone(id, false, true, done);
            }, Qt::QueuedConnection);
    });
    connect(_replica, &QThread::finished, this, [this] {
        _replica->deleteLater();
        _replica = nullptr;
    });
    _busyHere = true;
    _outcome->setText(tr("Simulating the plan on a virtual cell …"));
    _replica->start();
    updateUi();
    return true;
}

void RunPanel::startReplay(std::vector<ReplayFrame> frames) {
    _replay = std::move(frames);
    _replayIndex = 0;
    if (_replay.empty()) return;
    _replayStart_ms = QDateTime::currentMSecsSinceEpoch();
    _replayTimer.start();
}

void RunPanel::onReplayTick() {
#ifdef SNAPID_HAVE_PARTVIEWER
    auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer");
#endif
    const double t = _replay.empty() ? 0.0 : _replay.front().t_s + (QDateTime::currentMSecsSinceEpoch() - _replayStart_ms) / 1000.0;
    while (_replayIndex + 1 < _replay.size() && _replay[_replayIndex + 1].t_s <= t) ++_replayIndex;
    if (_replayIndex < _replay.size()) {
#ifdef SNAPID_HAVE_PARTVIEWER
        if (viewer) {
            viewer->setLiveTrialRunning(true);
            viewer->setJointAngles(_replay[_replayIndex].q);
            viewer->setPartPose(_replay[_replayIndex].tcp);
        }
#endif
    }
    if (_replayIndex + 1 >= _replay.size()) {
        _replayTimer.stop();
#ifdef SNAPID_HAVE_PARTVIEWER
        if (viewer) viewer->setLiveTrialRunning(false);
#endif
    }
}

bool RunPanel::execute() {
    RunRecord* run = currentRun() ? &_runs.back() : nullptr;
    if (run && run->status == RunStatus::Discarded) _outcome->setText(run->message);
    if (!run || !run->plan || run->status != RunStatus::Identified || _busyHere) return false;
    CellSession& cell = _window.cellSession();
    QMessageBox confirm(QMessageBox::Warning, tr("Execute the recovery plan"),
                        tr("Run the recovery plan for state %1 on %2?").arg(run->plan->state).arg(cell.robotName()),
                        QMessageBox::Yes | QMessageBox::Cancel, this);
    confirm.setObjectName(QStringLiteral("executeConfirmation"));
    confirm.setInformativeText(tr("Plan:\n%1\n\nLimits in force (the safety envelope refuses any move outside them; "
                                  "Stop or Esc halts the arm at any time):\n%2")
                                   .arg(planText(*run->plan), limitsText()));
    confirm.setDefaultButton(QMessageBox::Cancel);
    confirm.setEscapeButton(QMessageBox::Cancel);
    if (confirm.exec() != QMessageBox::Yes) {
        _outcome->setText(tr("Execution cancelled: nothing moved."));
        return false;
    }
    // The state may have changed while the dialog was open.
    run = currentRun() ? &_runs.back() : nullptr;
    if (!run || !run->plan || run->status != RunStatus::Identified || _busyHere) return false;
    if (!startPlanJob(kExecuteJob, *run, false)) {
        _outcome->setText(tr("The cell is busy."));
        return false;
    }
    _outcome->setText(tr("Executing the plan on %1 … (Esc stops)").arg(cell.robotName()));
    updateUi();
    return true;
}

void RunPanel::onPlanDone(const QString& runId, bool onSession, bool simulation, const snapid::cell::PlanExecution& done) {
    RunRecord* run = findRun(runId);
    if (!onSession) _busyHere = false;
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
        _outcome->setText(simulation ? tr("Simulation stopped: the arm halted.") : tr("Execution stopped: the arm halted."));
    } else if (simulation && !onSession) {
        // The real cell has not moved: the plan can still be executed there.
        _outcome->setText(done.seated ? tr("Simulation: the plan would seat the part on the virtual cell.")
                                      : tr("Simulation: the plan would NOT seat the part on the virtual cell."));
    } else {
        run->status = simulation ? RunStatus::Simulated : RunStatus::Executed;
        _outcome->setText(simulation ? (done.seated ? tr("Simulation: seated — the plan recovers the part on the virtual cell.")
                                                    : tr("Simulation: not seated — the plan does not recover the part here."))
                                     : (done.seated ? tr("Executed: seated.") : tr("Executed: not seated.")));
    }
    log(*run);
    refreshRunsList();
    updateUi();
    emit runEnded(runId);
}

void RunPanel::onJobFinished(const QString& name, bool stopped, const QString& error) {
    if (name != kInsertionJob && name != kSimulateJob && name != kExecuteJob) return;
    _busyHere = false;
    RunRecord* run = currentRun() ? &_runs.back() : nullptr;
    if (run && (stopped || !error.isEmpty())) {
        const bool recorded = (name == kSimulateJob && run->simulation) || (name == kExecuteJob && run->execution);
        if (!recorded || !error.isEmpty()) {
            // After a Stop the next motion is refused by the latch: the error is the latched stop.
            run->status = stopped ? RunStatus::Stopped : RunStatus::Failed;
            run->message = stopped && error.isEmpty() ? stopMessage() : error;
            _banner->setText(stopped ? tr("Run %1 stopped: the arm halted.").arg(run->id)
                                     : tr("Run %1 failed: %2").arg(run->id, error));
            if (name != kInsertionJob) // not "Simulating …" or "Executing …" any more
                _outcome->setText(stopped ? tr("Stopped: the arm halted. %1").arg(run->message)
                                          : tr("Failed, the arm stopped: %1").arg(error));
            if (!error.isEmpty()) qCWarning(lcRun, "Run %s: %s", qPrintable(run->id), qPrintable(error));
            log(*run);
            refreshRunsList();
            emit runEnded(run->id);
        }
    }
    updateUi();
}

bool RunPanel::addToDataset() {
    RunRecord* run = currentRun() ? &_runs.back() : nullptr;
    auto* project = _window.project();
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
        qCWarning(lcRun, "Run %s: cannot add to the dataset: %s", qPrintable(run->id), e.what());
        return false;
    }
    log(*run);
    _window.reloadDataset();
    _outcome->setText(tr("Added to dataset '%1' as trial %2.")
                          .arg(QString::fromStdString(project->activeDataset()), run->addedAsTrial));
    refreshRunsList();
    updateUi();
    return true;
}

void RunPanel::log(RunRecord& run) {
    if (!_window.project()) return;
    // Written on the log writer's one thread, in order: the log holds the recorded phases, whose
    // JSON takes longer than a frame to write.
    const std::filesystem::path folder = _window.project()->folder();
    _logWriter.start([this, folder, run] {
        QString error;
        try {
            writeRunLog(folder, run);
        } catch (const std::exception& e) {
            error = QString::fromStdString(e.what());
        }
        const QString file = QString::fromStdString(runLogFile(folder, run).string());
        // `this` outlives the writer (the destructor waits for it); the call is dropped if it goes.
        QMetaObject::invokeMethod(this, [this, id = run.id, file, error] {
            if (!error.isEmpty()) qCWarning(lcRun, "Run %s: cannot write its log: %s", qPrintable(id), qPrintable(error));
            else emit runLogged(file);
        }, Qt::QueuedConnection);
    });
}

void RunPanel::refreshRunsList() {
    // Rebuilt on every change of a run; the selected row stays selected.
    const QListWidgetItem* selected = _runsList->currentItem();
    const QString selectedId = selected ? selected->data(kRunIdRole).toString() : QString();
    const QSignalBlocker block(_runsList);
    _runsList->clear();
    QSet<QString> listed;
    auto add = [this, &listed](const QString& id, const QString& line, bool earlier) {
        auto* item = new QListWidgetItem(line, _runsList);
        item->setData(kRunIdRole, id);
        item->setData(kEarlierRole, earlier);
        if (earlier) item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        listed.insert(id);
    };
    auto describe = [](const QString& id, const QString& started, const snapid::cell::PoseOffset& offset,
                       std::optional<int> state, const QString& status, const QString& outcome) {
        const QDateTime time = QDateTime::fromString(started, Qt::ISODate).toLocalTime();
        QString line = QStringLiteral("%1  %2  dx %3, dθz %4")
                           .arg(id, time.isValid() ? time.toString(QStringLiteral("yyyy-MM-dd HH:mm")) : started)
                           .arg(offset.dx_mm, 0, 'f', 2)
                           .arg(offset.dtheta_z_deg, 0, 'f', 2);
        if (state) line += tr("  state %1").arg(*state);
        line += QStringLiteral("  %1").arg(status);
        if (!outcome.isEmpty()) line += QStringLiteral(" (%1)").arg(outcome);
        return line;
    };
    for (auto it = _runs.rbegin(); it != _runs.rend(); ++it) {
        QString line = describe(it->id, it->started, it->offset,
                                it->insertion ? std::optional<int>(it->insertion->decision.state) : std::nullopt,
                                runStatusKey(it->status), it->outcome());
        if (!it->addedAsTrial.isEmpty()) line += tr("  in dataset");
        add(it->id, line, false);
    }
    for (const LoggedRun& r : _earlier) {
        if (listed.contains(r.id)) continue; // logged by this session
        QString line = describe(r.id, r.started, r.offset, r.decision ? std::optional<int>(r.decision->state) : std::nullopt,
                                loggedStatusText(r), r.outcome);
        if (!r.datasetTrial.isEmpty()) line += tr("  in dataset");
        add(r.id, line, true);
    }
    for (int row = 0; row < _runsList->count(); ++row)
        if (!selectedId.isEmpty() && _runsList->item(row)->data(kRunIdRole).toString() == selectedId) _runsList->setCurrentRow(row);
}

void RunPanel::readEarlierRuns() {
    if (!_window.project()) return;
    const std::filesystem::path folder = _window.project()->folder();
    _earlierScan.setFuture(QtConcurrent::run([folder] { return readRunLogs(folder); }));
}

void RunPanel::followCurrentRun() {
    const QSignalBlocker block(_runsList);
    _runsList->setCurrentItem(nullptr);
}

bool RunPanel::viewingOtherRun() const {
    const QListWidgetItem* item = _runsList->currentItem();
    if (!item) return false;
    return item->data(kEarlierRole).toBool() || !currentRun() || item->data(kRunIdRole).toString() != currentRun()->id;
}

void RunPanel::onRunSelected() {
    const QListWidgetItem* item = _runsList->currentItem();
    if (!item) return;
    const QString id = item->data(kRunIdRole).toString();
    if (item->data(kEarlierRole).toBool()) {
        for (const LoggedRun& r : _earlier)
            if (r.id == id) showLoggedRun(r);
    } else if (const RunRecord* run = findRun(id)) {
        clearViews();
        if (run->insertion) showDecision(*run);
        showPlan(*run);
        if (!run->outcome().isEmpty()) _outcome->setText(tr("Run %1: %2").arg(run->id, run->outcome()));
    }
    updateUi();
}

void RunPanel::showLoggedRun(const LoggedRun& run) {
    clearViews();
    if (run.decision) {
        const LoggedRun::Decided& d = *run.decision;
        _banner->setText(decisionText(d.state, d.probability, d.probed, d.assemblyState, d.uncertain));
        _banner->setStyleSheet(bannerStyle(d.state));
    } else {
        _banner->setText(tr("Run %1: no decision (%2)").arg(run.id, loggedStatusText(run)));
    }
    _plan->addItems(numbered(run.planSteps));
    QString text = tr("Earlier run %1 (%2, model %3): %4")
                       .arg(run.id, run.started, run.modelVersion.isEmpty() ? tr("none") : run.modelVersion,
                            run.outcome.isEmpty() ? loggedStatusText(run) : run.outcome);
    if (!run.message.isEmpty()) text += QStringLiteral(" — %1").arg(run.message);
    if (run.interrupted()) text += QStringLiteral(" — %1").arg(tr("the Studio ended during this run; its log has no outcome"));
    _outcome->setText(text);
}

RunRecord* RunPanel::findRun(const QString& id) {
    for (auto& r : _runs)
        if (r.id == id) return &r;
    return nullptr;
}

} // namespace snapid::studio::run
