// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/RunPanel.h"
#include "CoreMessageText.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"
#include "workflows/collection/TaughtStartArm.h"

#include "cell/SafetyLimits.h"
#include "common/MotionPlanText.h"
#include "common/SafetyLimitText.h"
#include "method/State.h"

#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QStyledItemDelegate>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSet>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace snapid::studio::run {

namespace {

/// A run's status or outcome (the run log's key words, runStatusKey()) in the UI's language.
QString runWordText(const QString& key) {
    static const std::pair<const char*, const char*> kWords[] = {
        {"running", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "running")},
        {"identified", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "identified")},
        {"simulated", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "simulated")},
        {"executed", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "executed")},
        {"stopped", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "stopped")},
        {"failed", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "failed")},
        {"discarded", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "discarded")},
        {"seated", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "seated")},
        {"not seated", QT_TRANSLATE_NOOP("snapid::studio::run::RunPanel", "not seated")},
    };
    for (const auto& [k, words] : kWords)
        if (key == QLatin1String(k)) return RunPanel::tr(words);
    return key; // "interrupted" comes translated
}

/// An earlier session's run status for the list: a run logged as running was interrupted.
QString loggedStatusText(const LoggedRun& run) { return run.interrupted() ? RunPanel::tr("interrupted") : runWordText(run.status); }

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

QStringList planDescriptions(const snapid::MotionPlan& plan) { return snapid::widgets::motionPlanText(plan); }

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

/// A list row as tall as its text wrapped at the list's viewport (the style measures at the whole
/// widget's width otherwise, so a line that wraps once more when painted was cut).
class WrappedRowDelegate final : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override {
        QStyleOptionViewItem fitted(option);
        if (const auto* view = qobject_cast<const QAbstractItemView*>(option.widget))
            fitted.rect = QRect(0, 0, view->viewport()->width(), option.rect.height());
        return QStyledItemDelegate::sizeHint(fitted, index);
    }
};

/// Each row whole at any dock width: wrapped at the list's width, never elided.
/// A list that asks for its minimum height (a few lines) and takes more only from its column's
/// stretch: the 192 px every list asks for would make a wide dock's panel scroll.
class ShortList : public QListWidget {
public:
    ShortList(int lines, QWidget* parent) : QListWidget(parent) { setMinimumHeight(fontMetrics().height() * lines); }
    QSize sizeHint() const override { return {QListWidget::sizeHint().width(), minimumHeight()}; }
};

void wrapRows(QListWidget& list) {
    list.setWordWrap(true);
    list.setTextElideMode(Qt::ElideNone);
    list.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    list.setResizeMode(QListView::Adjust);
    list.setItemDelegate(new WrappedRowDelegate(&list));
}

} // namespace

RunPanel::RunPanel(WorkflowContext& context, WorkflowViews& views, QWidget* parent)
    : QWidget(parent), _context(context), _views(views), _session(new RunSession(context, this)) {
    setObjectName(QStringLiteral("runPanelContent"));
    buildUi();
    QSettings settings;
    settings.beginGroup(QStringLiteral("workflows/run"));
    _dx->setValue(settings.value(QStringLiteral("dx_mm"), 1.5).toDouble());
    _dtheta->setValue(settings.value(QStringLiteral("dtheta_z_deg"), -1.5).toDouble());
    _seed->setValue(settings.value(QStringLiteral("seed"), 1).toInt());
    settings.endGroup();
    connectSession();
    // The model may be deployed at any time: the Run button's state follows it.
    _refresh.setInterval(500);
    connect(&_refresh, &QTimer::timeout, this, &RunPanel::updateUi);
    _refresh.start();
    retranslateUi();
    refreshRunsList();
}

RunPanel::~RunPanel() {
    QSettings settings;
    settings.beginGroup(QStringLiteral("workflows/run"));
    settings.setValue(QStringLiteral("dx_mm"), _dx->value());
    settings.setValue(QStringLiteral("dtheta_z_deg"), _dtheta->value());
    settings.setValue(QStringLiteral("seed"), _seed->value());
}

QWidget* RunPanel::buildOffsetGroup() {
    auto* offsetBox = new QGroupBox(this);
    offsetBox->setObjectName(QStringLiteral("runOffsetGroup"));
    auto* form = new QFormLayout(offsetBox);
    _cellLabel = new QLabel(offsetBox);
    _cellLabel->setObjectName(QStringLiteral("runCellLabel"));
    _cellLabel->setWordWrap(true);
    form->addRow(_cellLabel);
    _dx = new CheckedDoubleSpinBox(offsetBox);
    _dx->setObjectName(QStringLiteral("runDxSpin"));
    _dx->setRange(-4.0, 4.0);
    _dx->setSingleStep(0.25);
    _dx->setDecimals(2);
    _dx->setSuffix(QStringLiteral(" mm"));
    _dtheta = new CheckedDoubleSpinBox(offsetBox);
    _dtheta->setObjectName(QStringLiteral("runDthetaSpin"));
    _dtheta->setRange(-4.0, 4.0);
    _dtheta->setSingleStep(0.25);
    _dtheta->setDecimals(2);
    _dtheta->setSuffix(QStringLiteral(" °"));
    _seed = new CheckedIntSpinBox(offsetBox);
    _seed->setObjectName(QStringLiteral("runSeedSpin"));
    _seed->setRange(1, 1000000);
    form->addRow(QStringLiteral("dx"), withRangeLabel(_dx));
    form->addRow(QStringLiteral("dθz"), withRangeLabel(_dtheta));
    form->addRow(tr("seed"), withRangeLabel(_seed));
    for (auto* entry : {_dx->entry(), _dtheta->entry(), _seed->entry()})
        connect(entry, &QLineEdit::textChanged, this, &RunPanel::updateUi);
    return offsetBox;
}

void RunPanel::buildUi() {
    // Three columns, one below the other, or side by side in a wide dock (the tree editor's row):
    // the offset and Run; the decision, its plan and its outcome; the steps and the runs.
    _columns = new QBoxLayout(QBoxLayout::TopToBottom, this);
    const auto newColumn = [this](int stretch) {
        auto* column = new QVBoxLayout;
        column->setContentsMargins(0, 0, 0, 0);
        _columns->addLayout(column, stretch);
        return column;
    };
    QVBoxLayout* layout = newColumn(0);
    QVBoxLayout* first = layout;
    layout->addWidget(buildOffsetGroup());
    _run = new QPushButton(this);
    _run->setObjectName(QStringLiteral("runInsertionButton"));
    connect(_run, &QPushButton::clicked, this, &RunPanel::runInsertion);
    layout->addWidget(_run);
    _hint = new QLabel(this);
    _hint->setObjectName(QStringLiteral("runHintLabel"));
    _hint->setWordWrap(true);
    layout->addWidget(_hint);

    first->addStretch(1); // beside the others, the column stays at the top
    layout = newColumn(0);
    QVBoxLayout* second = layout;
    _banner = new QLabel(this);
    _banner->setObjectName(QStringLiteral("decisionBanner"));
    _banner->setWordWrap(true);
    _banner->setMinimumHeight(40);
    _banner->setAlignment(Qt::AlignCenter);
    layout->addWidget(_banner);

    _plan = new QListWidget(this);
    _plan->setObjectName(QStringLiteral("planList"));
    _plan->setMaximumHeight(90);
    wrapRows(*_plan);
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

    // The decision's steps come after the plan's buttons: banner, plan and buttons fit a short dock.
    second->addStretch(1);
    layout = newColumn(1);
    _steps = new ShortList(4, this);
    _steps->setObjectName(QStringLiteral("runStepsList"));
    _steps->setMaximumHeight(120);
    wrapRows(*_steps);

    layout->addWidget(_steps);

    _runsList = new ShortList(5, this);
    _runsList->setObjectName(QStringLiteral("runsList"));
    wrapRows(*_runsList);
    connect(_runsList, &QListWidget::currentRowChanged, this, &RunPanel::onRunSelected);
    layout->addWidget(_runsList, 1);
    _add = new QPushButton(this);
    _add->setObjectName(QStringLiteral("addToDatasetButton"));
    connect(_add, &QPushButton::clicked, this, &RunPanel::addToDataset);
    layout->addWidget(_add);
}

void RunPanel::resizeEvent(QResizeEvent* event) {
    // Side by side, each column needs about the width of a narrow dock.
    const int sideBySide = 3 * fontMetrics().horizontalAdvance(QLatin1Char('M')) * 22;
    const auto direction = width() >= sideBySide ? QBoxLayout::LeftToRight : QBoxLayout::TopToBottom;
    if (_columns->direction() != direction) {
        _columns->setDirection(direction);
        // Side by side, equal widths (the wrapped texts take fewer lines); below each other, the
        // runs take the height left.
        const bool wide = direction == QBoxLayout::LeftToRight;
        for (int i = 0; i < _columns->count(); ++i) _columns->setStretch(i, wide || i == _columns->count() - 1 ? 1 : 0);
    }
    QWidget::resizeEvent(event);
}

void RunPanel::connectSession() {
    connect(_session, &RunSession::runStarted, this, &RunPanel::onRunStarted);
    connect(_session, &RunSession::stepReported, this, &RunPanel::onStep);
    connect(_session, &RunSession::runIdentified, this, &RunPanel::onIdentified);
    connect(_session, &RunSession::runHalted, this, &RunPanel::onHalted);
    connect(_session, &RunSession::runEnded, this, [this](const QString& runId) {
        revealNextStep(_banner, _outcome); // the outcome of Simulate or Execute
        _context.setAnyRunSeated(anyRunSeated());
        emit runEnded(runId);
    });
    connect(_session, &RunSession::runLogged, this, &RunPanel::runLogged);
    connect(_session, &RunSession::message, _outcome, &QLabel::setText);
    connect(_session, &RunSession::stateChanged, this, &RunPanel::updateUi);
    connect(_session, &RunSession::runsChanged, this, [this] {
        refreshRunsList();
        updateUi();
    });
    connect(_session, &RunSession::earlierRunsLoaded, this, [this] {
        refreshRunsList();
        emit earlierRunsLoaded();
    });
    connect(_session, &RunSession::projectReset, this, [this] {
        clearViews();
        refreshRunsList();
    });
    connect(_session, &RunSession::replayFrame, this, [this](const ReplayFrame& f) { _views.showReplayPose(f.q, f.tcp); });
    connect(_session, &RunSession::replayFinished, this, [this] { _views.endReplay(); });
}

void RunPanel::retranslateUi() {
    findChild<QGroupBox*>(QStringLiteral("runOffsetGroup"))->setTitle(tr("Offset"));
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

bool RunPanel::anyRunSeated() const {
    const QString seated = QStringLiteral("seated"); // RunRecord::outcome()'s word, as the run log stores it
    return std::any_of(runs().begin(), runs().end(), [&](const RunRecord& r) { return r.outcome() == seated; }) ||
           std::any_of(earlierRuns().begin(), earlierRuns().end(), [&](const LoggedRun& r) { return r.outcome == seated; });
}

void RunPanel::updateUi() {
    CellSession& cell = _context.cellSession();
    const bool virtualCell = cell.kind() == CellSession::Kind::Virtual;
    const StartPoseShift shift = _context.project() ? taughtStartPoseShift(*_context.project()) : StartPoseShift{};
    _cellLabel->setText((virtualCell ? tr("On the virtual cell: the commanded start-pose offset.")
                                     : tr("On %1: the offset as fixtured (used to label the run and to simulate it).")
                                           .arg(cell.robotName())) +
                        (shift.isNominal() ? QString() : QLatin1Char(' ') + tr("Start pose taught in the collection wizard: %1.")
                                                                             .arg(startPoseShiftText(shift))));
    _seed->setEnabled(virtualCell);
    const QString blocker = entryProblem().isEmpty() ? _session->runBlocker() : entryProblem();
    _run->setEnabled(blocker.isEmpty());
    _run->setToolTip(blocker.isEmpty() ? tr("Insert at the offset, stop at t_span and identify (Ctrl+Shift+I)") : blocker);
    _hint->setText(blocker);
    const bool idle = !_session->isBusy() && !cell.isBusy();
    _hint->setVisible(!blocker.isEmpty() && idle);

    const bool live = !viewingOtherRun() && currentRun();
    const QString planWhyNot = _session->planBlocker();
    const bool planReady = live && planWhyNot.isEmpty();
    _simulate->setEnabled(idle && planReady);
    _execute->setEnabled(idle && planReady && !cell.needsUser());
    _simulate->setToolTip(planWhyNot);
    _execute->setToolTip(planWhyNot);
    _add->setEnabled(idle && live && _session->canAddToDataset());
}

QString RunPanel::entryProblem() const {
    // The offset typed, not the last valid one: a refused entry blocks the run, saying why.
    if (!_dx->hasAcceptableInput()) return QStringLiteral("dx: ") + _dx->entryProblem();
    if (!_dtheta->hasAcceptableInput()) return QStringLiteral("dθz: ") + _dtheta->entryProblem();
    if (!_seed->hasAcceptableInput()) return tr("seed") + QStringLiteral(": ") + _seed->entryProblem();
    return {};
}

bool RunPanel::runInsertion() {
    const QString problem = entryProblem();
    if (const QString blocker = problem.isEmpty() ? _session->runBlocker() : problem; !blocker.isEmpty()) {
        _hint->setText(blocker);
        _hint->setVisible(true);
        return false;
    }
    snapid::cell::PoseOffset offset;
    offset.dx_mm = _dx->value();
    offset.dtheta_z_deg = _dtheta->value();
    const QString whyNot = _session->startInsertion(offset, static_cast<std::uint64_t>(_seed->value()));
    if (!whyNot.isEmpty()) _hint->setText(whyNot);
    return whyNot.isEmpty();
}

void RunPanel::onRunStarted(const QString& runId) {
    const RunRecord* run = _session->findRun(runId);
    _views.liveTrialStarted();
    followCurrentRun();
    clearViews();
    _banner->setText(tr("Inserting at dx %1 mm, dθz %2° …").arg(run->offset.dx_mm, 0, 'f', 2).arg(run->offset.dtheta_z_deg, 0, 'f', 2));
    refreshRunsList();
    updateUi();
}

void RunPanel::onStep(const QString& runId, const snapid::cell::RecoveryStep& step) {
    const RunRecord* run = _session->findRun(runId);
    if (!run || run != currentRun() || viewingOtherRun()) return;
    _steps->addItem(QStringLiteral("%1  %2").arg(step.time_s, 6, 'f', 2).arg(recoveryStepText(step)));
    _steps->scrollToBottom();
    // The banner shows the run's decision: the plan's re-identifications (after a retry's insertion)
    // go to the steps only, so that "probing …" does not stay there once the plan has ended.
    if (!run->plan && step.kind == snapid::cell::RecoveryStepKind::Identify && step.state && step.uncertain &&
        _session->probesWhenUncertain())
        _banner->setText(tr("State %1? The assembly tree is uncertain — probing …").arg(*step.state));
}

void RunPanel::onIdentified(const QString& runId) {
    const RunRecord* run = _session->findRun(runId);
    if (!run) return;
    if (run == currentRun()) followCurrentRun(); // the live run's decision takes the views over
    showDecision(*run);
    showPlan(*run);
    refreshRunsList();
    revealNextStep(_banner, _outcome);
    emit runIdentified(runId);
}

void RunPanel::revealNextStep(QWidget* from, QWidget* to) {
    // The dock scrolls when the panel is taller than it (ScreenFit): show what to read and press next.
    for (QWidget* w = parentWidget(); w; w = w->parentWidget())
        if (auto* scroll = qobject_cast<QScrollArea*>(w)) {
            scroll->ensureWidgetVisible(from, 0, 0);
            scroll->ensureWidgetVisible(to, 0, 0);
            return;
        }
}

void RunPanel::onHalted(const QString& runId, bool stopped, const QString& error, bool planJob) {
    const RunRecord* run = _session->findRun(runId);
    if (!run) return;
    _banner->setText(stopped ? tr("Run %1 stopped: the arm halted.").arg(run->id) : tr("Run %1 failed: %2").arg(run->id, error));
    if (planJob) // not "Simulating …" or "Executing …" any more
        _outcome->setText(stopped ? tr("Stopped: the arm halted. %1").arg(run->message)
                                  : tr("Failed, the arm stopped: %1").arg(error));
}

void RunPanel::showDecision(const RunRecord& run) {
    const snapid::Decision& d = run.insertion->decision;
    _banner->setText(decisionText(d.state, decisionProbability(d), d.probed, d.assemblyState, d.uncertain));
    _banner->setStyleSheet(bannerStyle(d.state));
    _views.showDecision(d, _session->settings().identify);
    snapid::Trial trial;
    trial.id = run.id.toStdString();
    trial.phases = run.insertion->phases;
    _views.showCurrentTrial(trial);
}

void RunPanel::showPlan(const RunRecord& run) {
    _plan->clear();
    if (!run.plan) return;
    _plan->addItems(numbered(planDescriptions(*run.plan)));
    _views.showToolPath(planPath(run.decisionPose, *run.plan));
    _outcome->setText(tr("Plan for state %1: Simulate to try it on the virtual cell, Execute to run it on the cell.")
                          .arg(run.plan->state));
}

void RunPanel::clearViews() {
    _steps->clear();
    _plan->clear();
    _outcome->clear();
    _banner->setStyleSheet({});
    _banner->setText(tr("No decision yet"));
    _views.clearDecision();
    _views.showToolPath({});
}

QString RunPanel::limitsText(const snapid::MotionPlan& plan) const {
    // The limits the plan's steps must keep, by name (the key for the cell description after it).
    const QStringList keys = snapid::widgets::motionPlanLimitKeys(plan);
    QStringList lines;
    for (const auto& l : snapid::cell::safetyLimitsTable(_context.cellSession().safetyLimits())) {
        const QString key = QString::fromStdString(l.key);
        if (keys.contains(key))
            lines << tr("%1: %2 %3 (%4)").arg(snapid::widgets::safetyLimitName(key)).arg(l.value)
                         .arg(QString::fromStdString(l.unit), key).replace(QStringLiteral("  ("), QStringLiteral(" (")); // no unit
    }
    return lines.join(QLatin1Char('\n'));
}

bool RunPanel::simulate() { return _session->simulate(); }

bool RunPanel::execute() {
    const RunRecord* run = _session->runToCarryOut();
    if (!run) return false;
    QMessageBox confirm(QMessageBox::Warning, tr("Execute the recovery plan"),
                        tr("Run the recovery plan for state %1 on %2?").arg(run->plan->state).arg(_context.cellSession().robotName()),
                        QMessageBox::Yes | QMessageBox::Cancel, this);
    confirm.setObjectName(QStringLiteral("executeConfirmation"));
    confirm.setInformativeText(tr("Plan:\n%1\n\nLimits in force (the safety envelope refuses any move outside them; "
                                  "Stop or Esc halts the arm at any time):\n%2")
                                   .arg(numbered(planDescriptions(*run->plan)).join(QLatin1Char('\n')), limitsText(*run->plan)));
    confirm.setDefaultButton(QMessageBox::Cancel);
    confirm.setEscapeButton(QMessageBox::Cancel);
    if (confirm.exec() != QMessageBox::Yes) {
        _outcome->setText(tr("Execution cancelled: nothing moved."));
        return false;
    }
    // The state may have changed while the dialog was open: the session checks again.
    return _session->execute();
}

bool RunPanel::addToDataset() { return _session->addToDataset(); }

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
        item->setToolTip(line);
        if (earlier) item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
        listed.insert(id);
    };
    auto describe = [](const QString& id, const QString& started, const snapid::cell::PoseOffset& offset,
                       std::optional<int> state, const QString& status, const QString& outcome) {
        const QDateTime time = QDateTime::fromString(started, Qt::ISODate).toLocalTime();
        // Two lines (which and when; where and how it ended), each wrapped where the dock is narrow.
        QString line = QStringLiteral("%1  %2\ndx %3, dθz %4")
                           .arg(id, time.isValid() ? time.toString(QStringLiteral("yyyy-MM-dd HH:mm")) : started)
                           .arg(offset.dx_mm, 0, 'f', 2)
                           .arg(offset.dtheta_z_deg, 0, 'f', 2);
        if (state) line += tr("  state %1").arg(*state);
        line += QStringLiteral("  %1").arg(runWordText(status));
        // "stopped (stopped)" says it twice: the outcome only where it adds to the status.
        if (!outcome.isEmpty() && runWordText(outcome) != runWordText(status)) line += QStringLiteral(" (%1)").arg(runWordText(outcome));
        return line;
    };
    for (auto it = runs().rbegin(); it != runs().rend(); ++it) {
        QString line = describe(it->id, it->started, it->offset,
                                it->insertion ? std::optional<int>(it->insertion->decision.state) : std::nullopt,
                                runStatusKey(it->status), it->outcome());
        if (!it->addedAsTrial.isEmpty()) line += tr("  in dataset");
        add(it->id, line, false);
    }
    for (const LoggedRun& r : earlierRuns()) {
        if (listed.contains(r.id)) continue; // logged by this session
        QString line = describe(r.id, r.started, r.offset, r.decision ? std::optional<int>(r.decision->state) : std::nullopt,
                                loggedStatusText(r), r.outcome);
        if (!r.datasetTrial.isEmpty()) line += tr("  in dataset");
        add(r.id, line, true);
    }
    for (int row = 0; row < _runsList->count(); ++row)
        if (!selectedId.isEmpty() && _runsList->item(row)->data(kRunIdRole).toString() == selectedId) _runsList->setCurrentRow(row);
    _context.setAnyRunSeated(anyRunSeated()); // the Getting started checklist's last step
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
        for (const LoggedRun& r : earlierRuns())
            if (r.id == id) showLoggedRun(r);
    } else if (const RunRecord* run = _session->findRun(id)) {
        clearViews();
        if (run->insertion) showDecision(*run);
        showPlan(*run);
        if (!run->outcome().isEmpty()) _outcome->setText(tr("Run %1: %2").arg(run->id, runWordText(run->outcome())));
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
    QStringList steps; // logged in the core's English
    for (const QString& step : run.planSteps) steps << coreMessageText(step.toStdString());
    _plan->addItems(numbered(steps));
    QString text = tr("Earlier run %1 (%2, model %3): %4")
                       .arg(run.id, run.started, run.modelVersion.isEmpty() ? tr("none") : run.modelVersion,
                            run.outcome.isEmpty() ? loggedStatusText(run) : runWordText(run.outcome));
    if (!run.message.isEmpty()) text += QStringLiteral(" — %1").arg(coreMessageText(run.message.toStdString())); // a log may hold the core's English
    if (run.interrupted()) text += QStringLiteral(" — %1").arg(tr("the Studio ended during this run; its log has no outcome"));
    _outcome->setText(text);
}

} // namespace snapid::studio::run
