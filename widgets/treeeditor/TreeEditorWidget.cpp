// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeEditorWidget.h"

#include "treeeditor/SubtreeRetrainer.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeDiff.h"
#include "treeeditor/TreeEditCommands.h"
#include "treeeditor/TreeNodeInspector.h"

#include "common/TrialSelection.h"
#include "common/PhaseText.h"
#include "common/StateText.h"

#include "method/ModelFormat.h"
#include "method/State.h"
#include "method/TreeDot.h"
#include "method/Trainer.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace snapid::widgets {

TreeEditorWidget::TreeEditorWidget(QWidget* parent) : QWidget(parent) {
    _undo = new QUndoStack(this);
    _retrainer = new SubtreeRetrainer(this);

    _createActions();
    _createLayout();
    _connectSignals();

    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    if (settings.contains(QStringLiteral("splitter"))) _restoreSplitter(settings.value(QStringLiteral("splitter")).toByteArray());
    _fitAction->setChecked(settings.value(QStringLiteral("fit"), true).toBool());
    if (const auto p = phaseFromKey(settings.value(QStringLiteral("phase")).toString().toStdString())) _phase = *p;
    settings.endGroup();

    retranslateUi();
    clearModel();
}

void TreeEditorWidget::_createActions() {
    _toolbar = new QToolBar(this);
    _toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    _phaseLabel = new QLabel(this);
    _phaseBox = new QComboBox(this);
    _phaseBox->setSizeAdjustPolicy(QComboBox::AdjustToContents); // "assembly", "probe_px" whole
    _toolbar->addWidget(_phaseLabel);
    _toolbar->addWidget(_phaseBox);
    _toolbar->addSeparator();
    // Own actions rather than QUndoStack's, whose text grows with the command's ("Undo Split #12
    // on Fz {2} | {7}") and makes the tool bar jump; the command goes in the tooltip instead.
    _undoAction = new QAction(this);
    _redoAction = new QAction(this);
    _undoAction->setEnabled(false);
    _redoAction->setEnabled(false);
    connect(_undoAction, &QAction::triggered, _undo, &QUndoStack::undo);
    connect(_redoAction, &QAction::triggered, _undo, &QUndoStack::redo);
    connect(_undo, &QUndoStack::canUndoChanged, _undoAction, &QAction::setEnabled);
    connect(_undo, &QUndoStack::canRedoChanged, _redoAction, &QAction::setEnabled);
    connect(_undo, &QUndoStack::undoTextChanged, this, &TreeEditorWidget::_updateUndoTips);
    connect(_undo, &QUndoStack::redoTextChanged, this, &TreeEditorWidget::_updateUndoTips);
    // No Ctrl+Z / Ctrl+Shift+Z of their own: they would overlap the window's Edit > Undo, which
    // reaches this stack through a FocusUndoGroup while the editor has the focus.
    _retrainAction = new QAction(this);
    _retrainAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T)); // Ctrl+R is the window's Run One Trial
    _lockAction = new QAction(this);
    _lockAction->setCheckable(true);
    _lockAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    _collapseAction = new QAction(this);
    _collapseAction->setCheckable(true);
    _collapseAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    _fitAction = new QAction(this);
    _fitAction->setCheckable(true);
    _fitAction->setChecked(true);
    _fitAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    _zoomInAction = new QAction(this);
    _zoomInAction->setShortcuts(QKeySequence::ZoomIn);
    _zoomOutAction = new QAction(this);
    _zoomOutAction->setShortcuts(QKeySequence::ZoomOut);
    _exportAction = new QAction(this);
    _exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    for (QAction* a : {_retrainAction, _lockAction, _collapseAction, _fitAction, _zoomInAction, _zoomOutAction,
                       _exportAction}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    }
    for (QAction* a : {_undoAction, _redoAction}) _toolbar->addAction(a);
    _toolbar->addSeparator();
    for (QAction* a : {_retrainAction, _lockAction, _collapseAction}) _toolbar->addAction(a);
    _toolbar->addSeparator();
    for (QAction* a : {_fitAction, _zoomInAction, _zoomOutAction, _exportAction}) _toolbar->addAction(a);
    auto* spacer = new QWidget(this);
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    _toolbar->addWidget(spacer);
    _dirtyLabel = new QLabel(this);
    _toolbar->addWidget(_dirtyLabel);
}

void TreeEditorWidget::_createLayout() {
    _canvas = new TreeCanvas(this);
    _scroll = new QScrollArea(this);
    _scroll->setObjectName(QStringLiteral("treeScroll"));
    _scroll->setWidgetResizable(true);
    _scroll->setWidget(_canvas);
    _scroll->setBackgroundRole(QPalette::Base);
    // A new size of the view or the canvas (first show, dock resize, Fit, zoom) keeps the
    // selected node in view.
    _scroll->viewport()->installEventFilter(this);
    _canvas->installEventFilter(this);
    _inspector = new TreeNodeInspector(this);
    _diffView = new QPlainTextEdit(this);
    _diffView->setReadOnly(true);
    _diffView->setLineWrapMode(QPlainTextEdit::NoWrap);
    _sideTabs = new QTabWidget(this);
    // The inspector scrolls in a short tree editor (1280x800), instead of asking the window for
    // its height: the views above the tree keep theirs.
    _inspectorScroll = new QScrollArea(this);
    _inspectorScroll->setObjectName(QStringLiteral("inspectorScroll"));
    _inspectorScroll->setFrameShape(QFrame::NoFrame);
    _inspectorScroll->setWidgetResizable(true);
    _inspectorScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    _inspectorScroll->setWidget(_inspector);
    _inspector->installEventFilter(this);
    _sideTabs->addTab(_inspectorScroll, QString());
    _sideTabs->addTab(_diffView, QString());
    _treeTitle = new QLabel(this);
    _treeTitle->setObjectName(QStringLiteral("treeTitleLabel"));
    _treeTitle->setWordWrap(true); // a narrow canvas wraps the title rather than cutting it
    QFont titleFont = _treeTitle->font();
    titleFont.setBold(true);
    _treeTitle->setFont(titleFont);
    _treeTitle->setContentsMargins(4, 0, 4, 0);
    auto* treePane = new QWidget(this);
    auto* treeLayout = new QVBoxLayout(treePane);
    treeLayout->setContentsMargins(0, 0, 0, 0);
    treeLayout->setSpacing(2);
    treeLayout->addWidget(_treeTitle);
    treeLayout->addWidget(_scroll, 1);
    _splitter = new QSplitter(Qt::Horizontal, this);
    _splitter->addWidget(treePane);
    _splitter->addWidget(_sideTabs);
    _splitter->setStretchFactor(0, 3);
    _splitter->setStretchFactor(1, 1);
    // Neither the canvas nor the inspector can be dragged away for good, and the canvas keeps room
    // for a tree beside the inspector's tables.
    _splitter->setChildrenCollapsible(false);
    _scroll->setMinimumWidth(fontMetrics().horizontalAdvance(QLatin1Char('M')) * 14);

    _status = new QLabel(this);
    _status->setWordWrap(true);
    _progress = new QProgressBar(this);
    _progress->setVisible(false);
    _cancel = new QPushButton(this);
    _cancel->setVisible(false);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(_status, 1);
    bottom->addWidget(_progress);
    bottom->addWidget(_cancel);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(_toolbar);
    layout->addWidget(_splitter, 1);
    layout->addLayout(bottom);
}

void TreeEditorWidget::_connectSignals() {
    connect(_phaseBox, &QComboBox::activated, this, [this](int index) {
        if (index >= 0) setCurrentPhase(static_cast<Phase>(_phaseBox->itemData(index).toInt()));
    });
    connect(_canvas, &TreeCanvas::nodeClicked, this, [this](int id) { _select(id, true); });
    connect(_canvas, &TreeCanvas::nodeRequested, this, [this](int id) { _select(id, true); });
    connect(_canvas, &TreeCanvas::panRequested, this, [this](const QPoint& delta) {
        _freshTree = false;
        _scroll->horizontalScrollBar()->setValue(_scroll->horizontalScrollBar()->value() + delta.x());
        _scroll->verticalScrollBar()->setValue(_scroll->verticalScrollBar()->value() + delta.y());
    });
    for (QScrollBar* bar : {_scroll->horizontalScrollBar(), _scroll->verticalScrollBar()})
        connect(bar, &QScrollBar::actionTriggered, this, [this] { _freshTree = false; }); // the user scrolls
    connect(_inspector, &TreeNodeInspector::candidateChosen, this,
            [this](int index) { chooseCandidate(_phase, _selected, index); });
    connect(_inspector, &TreeNodeInspector::moveStateRequested, this,
            [this](int state) { moveStateToOtherSide(_phase, _selected, state); });
    connect(_inspector, &TreeNodeInspector::retrainRequested, this, [this] { retrainSubtree(_phase, _selected); });
    connect(_inspector, &TreeNodeInspector::lockToggled, this,
            [this](bool locked) { setNodeLocked(_phase, _selected, locked); });
    connect(_inspector, &TreeNodeInspector::collapseToggled, this,
            [this](bool folded) { setSubtreeCollapsed(_phase, _selected, folded); });
    connect(_retrainAction, &QAction::triggered, this, [this] { retrainSubtree(_phase, _selected); });
    connect(_lockAction, &QAction::triggered, this, [this](bool on) { setNodeLocked(_phase, _selected, on); });
    connect(_collapseAction, &QAction::triggered, this,
            [this](bool on) { setSubtreeCollapsed(_phase, _selected, on); });
    connect(_fitAction, &QAction::toggled, this, [this](bool fit) {
        _canvas->setFitToView(fit);
        _saveSettings();
    });
    connect(_zoomInAction, &QAction::triggered, this, [this] {
        _canvas->zoomBy(1.25);
        _fitAction->setChecked(false);
    });
    connect(_zoomOutAction, &QAction::triggered, this, [this] {
        _canvas->zoomBy(0.8);
        _fitAction->setChecked(false);
    });
    connect(_exportAction, &QAction::triggered, this, &TreeEditorWidget::_exportWithDialog);
    connect(_cancel, &QPushButton::clicked, this, &TreeEditorWidget::cancelRetraining);
    connect(_retrainer, &SubtreeRetrainer::progressChanged, this,
            [this](int done, int total, int nodeId, int nodesDone) {
                _progress->setMaximum(std::max(1, total));
                _progress->setValue(std::min(done, std::max(1, total)));
                _progress->setFormat(tr("node %1: %v / %m candidates (%2 nodes done)").arg(nodeId).arg(nodesDone));
            });
    connect(_retrainer, &SubtreeRetrainer::recalibrationStarted, this, [this](int folds) {
        _progress->setRange(0, 0);
        _progress->setFormat(tr("recalibrating on %1 folds\u2026").arg(folds));
    });
    connect(_retrainer, &SubtreeRetrainer::finished, this, &TreeEditorWidget::_retrainDone);
    connect(_splitter, &QSplitter::splitterMoved, this, [this] { _saveSettings(); });
}

TreeEditorWidget::~TreeEditorWidget() {
    // The retrainer waits for its worker; the undo stack must not call back into a half-destroyed widget.
    _undo->disconnect(this);
}

QSize TreeEditorWidget::sizeHint() const { return QSize(1280, 760); }

void TreeEditorWidget::retranslateUi() {
    _phaseLabel->setText(tr("Phase "));
    _undoAction->setText(tr("Undo"));
    _redoAction->setText(tr("Redo"));
    _updateUndoTips();
    _retrainAction->setText(tr("Retrain subtree"));
    _retrainAction->setToolTip(tr("Grow the selected node's subtree again (Ctrl+T); locked nodes keep their split"));
    _lockAction->setText(tr("Lock"));
    _lockAction->setToolTip(tr("Lock the selected node so that retraining keeps its split (Ctrl+L)"));
    _collapseAction->setText(tr("Collapse"));
    _collapseAction->setToolTip(tr("Hide or show the subtree under the selected node (Ctrl+K)"));
    _fitAction->setText(tr("Fit"));
    _fitAction->setToolTip(tr("Scale the tree to the view, never below legible text: a larger tree scrolls (Ctrl+0). Ctrl+wheel zooms; drag empty space to move the tree"));
    _zoomInAction->setText(tr("Zoom in"));
    _zoomOutAction->setText(tr("Zoom out"));
    _exportAction->setText(tr("Export\u2026"));
    _exportAction->setToolTip(tr("Export the tree as PNG, SVG or Graphviz DOT (Ctrl+Shift+E)"));
    _sideTabs->setTabText(0, tr("Node"));
    _sideTabs->setTabText(1, tr("Changes vs deployed"));
    _cancel->setText(tr("Cancel"));
    _inspector->retranslateUi();
    _refreshPhaseBox();
    _refreshTree();
    _refreshDiff();
    _updateDirty();
    _refreshStatus();
}

void TreeEditorWidget::_updateUndoTips() {
    _undoAction->setToolTip(_undo->canUndo() ? tr("Undo: %1 (Edit > Undo while the tree editor has the focus)").arg(_undo->undoText())
                                             : tr("Nothing to undo"));
    _redoAction->setToolTip(_undo->canRedo() ? tr("Redo: %1 (Edit > Redo while the tree editor has the focus)").arg(_undo->redoText())
                                             : tr("Nothing to redo"));
}

void TreeEditorWidget::_restoreSplitter(const QByteArray& state) {
    _splitter->restoreState(state);
    // A state saved by an older version also restores "collapsible" and may hold a folded pane.
    _splitter->setChildrenCollapsible(false);
    const QList<int> sizes = _splitter->sizes();
    if (sizes.size() != 2 || sizes.contains(0)) resetLayout();
}

void TreeEditorWidget::resetLayout() {
    const int width = std::max(_splitter->width(), sizeHint().width());
    _splitter->setSizes({width * 3 / 4, width - width * 3 / 4});
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    settings.remove(QStringLiteral("splitter"));
}

void TreeEditorWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

bool TreeEditorWidget::eventFilter(QObject* watched, QEvent* event) {
    if (watched == _inspector && (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Show))
        _keepInspectorWhole();
    if ((watched == _canvas || watched == _scroll->viewport())
        && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
        _revealSelectedLater();
    return QWidget::eventFilter(watched, event);
}

// ---- model and data -------------------------------------------------------------------------

void TreeEditorWidget::setModel(const Model& model, const Dataset* training) {
    setModel(model, training, model.settings);
}

void TreeEditorWidget::setModel(const Model& model, const Dataset* training, const TrainingSettings& settings) {
    // The model this editor just produced, handed back by a window that mirrors modelEdited:
    // keep the undo history, the selection and the folds; only the training data are refreshed.
    const bool same = _hasModel && !isRetraining() && modelToJson(model) == modelToJson(_model);
    if (!same) cancelRetraining();
    _model = model;
    _hasModel = true;
    _settings = settings;
    _setTrainingData(training);
    _trials = training ? std::make_shared<Dataset>(*training) : nullptr;
    if (same) {
        _refreshInspector();
        _updateActions();
        _refreshStatus();
        return;
    }
    _revision = _cleanRevision = ++_lastRevision;
    _undo->clear();
    _folded.clear();
    _selected = -1;
    if (!_model.phase(_phase) && !_model.phases.empty()) _phase = _model.phases.front().phase;
    _refreshPhaseBox();
    _refreshTree();
    _freshTree = true;
    _select(0, true); // the root: views that follow the selection show it
    _refreshDiff();
    _updateDirty();
    _refreshStatus();
    _followCurrentTrial();
}

void TreeEditorWidget::clearModel() {
    cancelRetraining();
    _model = {};
    _hasModel = false;
    _trials.reset();
    _decisionTrial.clear();
    _training.clear();
    _trainingProblem.clear();
    _labelledIds.clear();
    _undo->clear();
    _folded.clear();
    _selected = -1;
    _revision = _cleanRevision = ++_lastRevision;
    _refreshPhaseBox();
    _refreshTree();
    _refreshInspector();
    _refreshDiff();
    _updateDirty();
    _refreshStatus();
}

QString TreeEditorWidget::retrainUnavailableReason() const {
    if (!_hasModel) return tr("no model");
    const auto it = _trainingProblem.find(_phase);
    return it == _trainingProblem.end() ? QString() : it->second;
}

void TreeEditorWidget::setDeployedModel(const Model& deployed) {
    _deployed = deployed;
    if (_hasModel && modelToJson(deployed) == modelToJson(_model)) _cleanRevision = _revision;
    _refreshDiff();
    _updateDirty();
}

void TreeEditorWidget::clearDeployedModel() {
    _deployed.reset();
    _refreshDiff();
}

QStringList TreeEditorWidget::deployedDiff() const {
    if (!_deployed || !_hasModel) return {};
    return diffText(diffModels(*_deployed, _model));
}

bool TreeEditorWidget::isDirty() const { return _hasModel && _revision != _cleanRevision; }

void TreeEditorWidget::markClean() {
    _cleanRevision = _revision;
    _updateDirty();
}

void TreeEditorWidget::setSelection(TrialSelection* selection) {
    if (_selection) disconnect(_selection, nullptr, this, nullptr);
    _selection = selection;
    if (!_selection) return;
    connect(_selection, &TrialSelection::currentChanged, this, &TreeEditorWidget::_followCurrentTrial);
    _followCurrentTrial();
}

void TreeEditorWidget::_followCurrentTrial() {
    const QString id = _selection ? _selection->current() : QString();
    const Trial* trial = _hasModel && _trials && !id.isEmpty() ? _trials->findTrial(id.toStdString()) : nullptr;
    if (!trial) {
        if (!_decisionTrial.isEmpty()) clearDecision(); // a run's decision stays
        return;
    }
    try {
        const IdentifySettings settings = _identifySettings;
        setDecision(identifyTrial(_model, trial->phases, settings, trial->id), settings);
        _decisionTrial = id;
    } catch (const std::exception& e) {
        clearDecision();
        _status->setText(tr("Trial %1: %2").arg(id, QString::fromStdString(e.what())));
    }
}

void TreeEditorWidget::setDecision(const Decision& decision, const IdentifySettings& settings) {
    _decisionTrial.clear();
    _decision = decision;
    _identifySettings = settings;
    _refreshTree();
    _refreshStatus();
}

void TreeEditorWidget::clearDecision() {
    _decisionTrial.clear();
    _decision.reset();
    _refreshTree();
    _refreshStatus();
}

void TreeEditorWidget::setCurrentPhase(Phase phase) {
    if (!_hasModel || !_model.phase(phase)) return;
    const bool changed = phase != _phase;
    _phase = phase;
    _refreshPhaseBox();
    if (changed) {
        _selected = -1;
        _refreshTree();
        _freshTree = true;
        _select(0, true);
        _refreshStatus();
        _saveSettings();
    }
}

void TreeEditorWidget::selectNode(Phase phase, int nodeId) {
    if (!_hasModel || !_model.phase(phase)) return;
    if (phase != _phase) {
        _phase = phase;
        _selected = -1;
        _refreshPhaseBox();
        _refreshTree();
    }
    _select(nodeId, true);
}

void TreeEditorWidget::_select(int nodeId, bool announce) {
    const TreeNode* n = _node(_phase, nodeId);
    if (!n) nodeId = -1;
    const bool changed = nodeId != _selected;
    if (changed && _selected >= 0) _freshTree = false; // the user went elsewhere in the tree
    _selected = nodeId;
    _canvas->setSelectedNode(nodeId);
    _revealSelected();
    _refreshInspector();
    _updateActions();
    if (announce && changed && nodeId >= 0) emit nodeSelected(_phase, nodeId);
}

void TreeEditorWidget::_revealSelected() {
    if (!_scroll->viewport()->isVisible()) return; // the next show reveals it
    const QRect box = _canvas->nodeRect(_selected);
    if (box.isEmpty()) return;
    if (_freshTree) {
        _scroll->verticalScrollBar()->setValue(0);
        _scroll->horizontalScrollBar()->setValue(box.center().x() - _scroll->viewport()->width() / 2);
    }
    constexpr int margin = 8;
    _scroll->ensureVisible(box.center().x(), box.center().y(), box.width() / 2 + margin, box.height() / 2 + margin);
}

void TreeEditorWidget::_keepInspectorWhole() {
    const int width = _inspector->minimumSizeHint().width() + _inspectorScroll->verticalScrollBar()->sizeHint().width();
    if (_inspectorScroll->minimumWidth() != width) _inspectorScroll->setMinimumWidth(width);
}

void TreeEditorWidget::_revealSelectedLater() {
    if (_revealPending) return;
    _revealPending = true;
    QTimer::singleShot(0, this, [this] {
        _revealPending = false;
        _revealSelected();
    });
}

const TreeNode* TreeEditorWidget::_node(Phase phase, int nodeId) const {
    if (!_hasModel) return nullptr;
    const PhaseModel* pm = _model.phase(phase);
    if (!pm || nodeId < 0 || nodeId >= static_cast<int>(pm->tree.nodes.size())) return nullptr;
    return &pm->tree.node(nodeId);
}

void TreeEditorWidget::_saveSettings() const {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    settings.setValue(QStringLiteral("splitter"), _splitter->saveState());
    settings.setValue(QStringLiteral("fit"), _fitAction->isChecked());
    settings.setValue(QStringLiteral("phase"), phaseKeyText(_phase));
    settings.endGroup();
}

} // namespace snapid::widgets
