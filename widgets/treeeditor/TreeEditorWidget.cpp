// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeEditorWidget.h"

#include "treeeditor/SubtreeRetrainer.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeDiff.h"
#include "treeeditor/TreeEditCommands.h"
#include "treeeditor/TreeNodeInspector.h"

#include "common/ViewExport.h"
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
#include <QSettings>
#include <QSplitter>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace snapid::widgets {

namespace {

const QString kSettingsGroup = QStringLiteral("views/treeeditor");

QString phaseText(Phase p) { return QString::fromLatin1(phaseKey(p).data(), static_cast<qsizetype>(phaseKey(p).size())); }

const PhasePath* pathOf(const Decision& d, Phase p) {
    switch (p) {
    case Phase::Assembly: return &d.assembly;
    case Phase::ProbePx: return d.probePx ? &*d.probePx : nullptr;
    case Phase::ProbeNx: return d.probeNx ? &*d.probeNx : nullptr;
    }
    return nullptr;
}

} // namespace

TreeEditorWidget::TreeEditorWidget(QWidget* parent) : QWidget(parent) {
    _undo = new QUndoStack(this);
    _retrainer = new SubtreeRetrainer(this);

    _toolbar = new QToolBar(this);
    _toolbar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    _phaseLabel = new QLabel(this);
    _phaseBox = new QComboBox(this);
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
    _undoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Z)});
    _redoAction->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    _retrainAction = new QAction(this);
    _retrainAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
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
    for (QAction* a : {_undoAction, _redoAction, _retrainAction, _lockAction, _collapseAction, _fitAction,
                       _zoomInAction, _zoomOutAction, _exportAction}) {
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

    _canvas = new TreeCanvas(this);
    _scroll = new QScrollArea(this);
    _scroll->setWidgetResizable(true);
    _scroll->setWidget(_canvas);
    _scroll->setBackgroundRole(QPalette::Base);
    _inspector = new TreeNodeInspector(this);
    _diffView = new QPlainTextEdit(this);
    _diffView->setReadOnly(true);
    _diffView->setLineWrapMode(QPlainTextEdit::NoWrap);
    _sideTabs = new QTabWidget(this);
    _sideTabs->addTab(_inspector, QString());
    _sideTabs->addTab(_diffView, QString());
    _splitter = new QSplitter(Qt::Horizontal, this);
    _splitter->addWidget(_scroll);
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

    connect(_phaseBox, &QComboBox::activated, this, [this](int index) {
        if (index >= 0) setCurrentPhase(static_cast<Phase>(_phaseBox->itemData(index).toInt()));
    });
    connect(_canvas, &TreeCanvas::nodeClicked, this, [this](int id) { _select(id, true); });
    connect(_canvas, &TreeCanvas::nodeRequested, this, [this](int id) { _select(id, true); });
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
    connect(_retrainer, &SubtreeRetrainer::finished, this, &TreeEditorWidget::_retrainDone);
    connect(_splitter, &QSplitter::splitterMoved, this, [this] { _saveSettings(); });

    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    if (settings.contains(QStringLiteral("splitter")))
        _splitter->restoreState(settings.value(QStringLiteral("splitter")).toByteArray());
    _fitAction->setChecked(settings.value(QStringLiteral("fit"), true).toBool());
    if (const auto p = phaseFromKey(settings.value(QStringLiteral("phase")).toString().toStdString())) _phase = *p;
    settings.endGroup();

    retranslateUi();
    clearModel();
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
    _retrainAction->setToolTip(tr("Grow the selected node's subtree again (Ctrl+R); locked nodes keep their split"));
    _lockAction->setText(tr("Lock"));
    _lockAction->setToolTip(tr("Lock the selected node so that retraining keeps its split (Ctrl+L)"));
    _collapseAction->setText(tr("Collapse"));
    _collapseAction->setToolTip(tr("Hide or show the subtree under the selected node (Ctrl+K)"));
    _fitAction->setText(tr("Fit"));
    _fitAction->setToolTip(tr("Scale the tree to the view (Ctrl+0); Ctrl+wheel zooms"));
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
    _undoAction->setToolTip(_undo->canUndo() ? tr("Undo: %1 (Ctrl+Z)").arg(_undo->undoText())
                                             : tr("Nothing to undo (Ctrl+Z)"));
    _redoAction->setToolTip(_undo->canRedo() ? tr("Redo: %1 (Ctrl+Shift+Z)").arg(_undo->redoText())
                                             : tr("Nothing to redo (Ctrl+Shift+Z)"));
}

void TreeEditorWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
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
    _select(0, true); // the root: views that follow the selection show it
    _refreshDiff();
    _updateDirty();
    _refreshStatus();
}

void TreeEditorWidget::_setTrainingData(const Dataset* training) {
    _training.clear();
    _trainingProblem.clear();
    for (const auto& pm : _model.phases) {
        if (!training) {
            _trainingProblem[pm.phase] = tr("no training data were given with the model");
            continue;
        }
        try {
            auto data = std::make_shared<PhaseTrainingData>(
                phaseTrainingData(*training, pm.phase, pm.tSpanSeconds, pm.rateHz));
            // Regrown nodes must see exactly the trials the tree was trained on.
            if (pm.tree.nodes.empty() || data->trialIds != pm.tree.root().trialIds) {
                _trainingProblem[pm.phase] =
                    tr("the training data (%1 labelled trials) are not the %2 trials this tree was trained on")
                        .arg(data->trialCount())
                        .arg(pm.tree.nodes.empty() ? 0 : pm.tree.root().sampleCount());
                continue;
            }
            _training[pm.phase] = std::move(data);
        } catch (const std::exception& e) {
            _trainingProblem[pm.phase] = QString::fromStdString(e.what());
        }
    }
}

void TreeEditorWidget::clearModel() {
    cancelRetraining();
    _model = {};
    _hasModel = false;
    _training.clear();
    _trainingProblem.clear();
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

void TreeEditorWidget::setDecision(const Decision& decision, const IdentifySettings& settings) {
    _decision = decision;
    _identifySettings = settings;
    _refreshTree();
    _refreshStatus();
}

void TreeEditorWidget::clearDecision() {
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
    _selected = nodeId;
    _canvas->setSelectedNode(nodeId);
    if (nodeId >= 0) {
        const QRect r = _canvas->nodeRect(nodeId);
        if (!r.isEmpty()) _scroll->ensureVisible(r.center().x(), r.center().y(), r.width(), r.height());
    }
    _refreshInspector();
    _updateActions();
    if (announce && changed && nodeId >= 0) emit nodeSelected(_phase, nodeId);
}

const TreeNode* TreeEditorWidget::_node(Phase phase, int nodeId) const {
    if (!_hasModel) return nullptr;
    const PhaseModel* pm = _model.phase(phase);
    if (!pm || nodeId < 0 || nodeId >= static_cast<int>(pm->tree.nodes.size())) return nullptr;
    return &pm->tree.node(nodeId);
}

// ---- edits ----------------------------------------------------------------------------------

bool TreeEditorWidget::chooseCandidate(Phase phase, int nodeId, int candidateIndex) {
    const TreeNode* n = _node(phase, nodeId);
    if (!n || n->isLeaf() || candidateIndex < 0 || candidateIndex >= static_cast<int>(n->candidates.size()))
        return false;
    const SplitCandidate& c = n->candidates[static_cast<size_t>(candidateIndex)];
    ForcedSplit forced;
    forced.component = c.component;
    forced.positiveStates = c.positiveStates;
    std::vector<int> rest;
    std::set_difference(n->states.begin(), n->states.end(), c.positiveStates.begin(), c.positiveStates.end(),
                        std::back_inserter(rest));
    return _startRetrain(phase, nodeId, forced,
                         tr("Split #%1 on %2").arg(nodeId).arg(splitText(c.component, c.positiveStates, rest)));
}

bool TreeEditorWidget::moveStateToOtherSide(Phase phase, int nodeId, int state) {
    const TreeNode* n = _node(phase, nodeId);
    if (!n || n->isLeaf()) return false;
    std::vector<int> positive = n->positiveStates;
    std::vector<int> negative = n->negativeStates;
    auto take = [state](std::vector<int>& from, std::vector<int>& to) {
        const auto it = std::find(from.begin(), from.end(), state);
        if (it == from.end()) return false;
        from.erase(it);
        to.insert(std::upper_bound(to.begin(), to.end(), state), state);
        return true;
    };
    if (!take(positive, negative) && !take(negative, positive)) return false;
    if (positive.empty() || negative.empty()) return false;
    ForcedSplit forced;
    forced.component = n->component;
    forced.positiveStates = positive;
    return _startRetrain(phase, nodeId, forced,
                         tr("Move state %1 at #%2 (%3)").arg(state).arg(nodeId)
                             .arg(splitText(n->component, positive, negative)));
}

bool TreeEditorWidget::retrainSubtree(Phase phase, int nodeId) {
    const TreeNode* n = _node(phase, nodeId);
    if (!n || n->isLeaf()) return false;
    return _startRetrain(phase, nodeId, {}, tr("Retrain subtree #%1 %2").arg(nodeId).arg(stateSetText(n->states)));
}

bool TreeEditorWidget::_startRetrain(Phase phase, int nodeId, const ForcedSplit& forced, const QString& text) {
    if (isRetraining()) return false;
    const auto data = _training.find(phase);
    if (data == _training.end()) {
        _status->setText(tr("Cannot retrain: %1.").arg(_trainingProblem.count(phase) ? _trainingProblem.at(phase)
                                                                                     : tr("no training data")));
        return false;
    }
    RetrainJob job;
    job.before = _model;
    job.data = data->second;
    job.settings = _settings;
    job.phase = phase;
    job.nodeId = nodeId;
    job.forced = forced;
    _jobRevision = _revision;
    _jobText = text;
    _jobPhase = phase;
    _jobFocus = _node(phase, nodeId)->states;
    if (!_retrainer->start(std::move(job))) return false;
    _progress->setRange(0, 0);
    _progress->setFormat(tr("starting\u2026"));
    _progress->setVisible(true);
    _cancel->setVisible(true);
    _status->setText(tr("Retraining: %1").arg(text));
    _refreshInspector();
    _updateActions();
    emit retrainingStarted(text);
    return true;
}

void TreeEditorWidget::_retrainDone(const RetrainResult& result) {
    _progress->setVisible(false);
    _cancel->setVisible(false);
    bool applied = false;
    QString message;
    if (!result.after) {
        message = result.cancelled ? tr("%1: cancelled").arg(_jobText) : tr("%1 failed: %2").arg(_jobText, result.error);
    } else if (_jobRevision != _revision || !_hasModel) {
        message = tr("%1: discarded, the model changed while it ran").arg(_jobText);
    } else {
        const quint64 after = ++_lastRevision;
        _undo->push(new ModelEditCommand(this, _jobText, _model, _revision, *result.after, after, _jobPhase, _jobFocus));
        applied = true;
        message = tr("%1: done").arg(_jobText);
    }
    _status->setText(message);
    _refreshInspector();
    _updateActions();
    emit retrainingFinished(applied, message);
}

bool TreeEditorWidget::setNodeLocked(Phase phase, int nodeId, bool locked) {
    const TreeNode* n = _node(phase, nodeId);
    if (!n || n->isLeaf() || n->locked == locked || isRetraining()) {
        _refreshInspector();
        _updateActions();
        return false;
    }
    Model after = _model;
    after.phase(phase)->tree.nodes[static_cast<size_t>(nodeId)].locked = locked;
    const QString text = locked ? tr("Lock #%1").arg(nodeId) : tr("Unlock #%1").arg(nodeId);
    _undo->push(new ModelEditCommand(this, text, _model, _revision, std::move(after), ++_lastRevision, phase, n->states));
    return true;
}

bool TreeEditorWidget::setSubtreeCollapsed(Phase phase, int nodeId, bool collapsed) {
    const TreeNode* n = _node(phase, nodeId);
    if (!n || n->isLeaf() || isSubtreeCollapsed(phase, nodeId) == collapsed) {
        _refreshInspector();
        _updateActions();
        return false;
    }
    const QString text = collapsed ? tr("Collapse #%1").arg(nodeId) : tr("Expand #%1").arg(nodeId);
    _undo->push(new FoldCommand(this, text, phase, n->states, collapsed));
    return true;
}

bool TreeEditorWidget::isSubtreeCollapsed(Phase phase, int nodeId) const {
    const TreeNode* n = _node(phase, nodeId);
    const auto it = _folded.find(phase);
    return n && it != _folded.end() && it->second.count(n->states) != 0;
}

bool TreeEditorWidget::isRetraining() const { return _retrainer->isRunning(); }

void TreeEditorWidget::cancelRetraining() {
    if (isRetraining()) _retrainer->cancel();
}

void TreeEditorWidget::_restoreModel(const Model& model, quint64 revision, Phase phase,
                                     const std::vector<int>& focusStates) {
    cancelRetraining(); // its result would be based on another model
    _model = model;
    _revision = revision;
    _phase = _model.phase(phase) ? phase : (_model.phases.empty() ? Phase::Assembly : _model.phases.front().phase);
    _refreshPhaseBox();
    _refreshTree();
    int focus = 0;
    if (const PhaseModel* pm = _model.phase(_phase))
        for (const auto& n : pm->tree.nodes)
            if (n.states == focusStates) focus = n.id;
    _selected = -1;
    _select(focus, true);
    _refreshDiff();
    _updateDirty();
    _refreshStatus();
    emit modelEdited(_model);
}

void TreeEditorWidget::_setFolded(Phase phase, const std::vector<int>& nodeStates, bool folded) {
    if (folded) _folded[phase].insert(nodeStates);
    else _folded[phase].erase(nodeStates);
    if (phase != _phase && _model.phase(phase)) {
        _phase = phase;
        _refreshPhaseBox();
    }
    _refreshTree();
    if (const PhaseModel* pm = _model.phase(_phase))
        for (const auto& n : pm->tree.nodes)
            if (n.states == nodeStates) _select(n.id, true);
    _refreshInspector();
    _updateActions();
}

// ---- views ----------------------------------------------------------------------------------

void TreeEditorWidget::_refreshPhaseBox() {
    const QSignalBlocker block(_phaseBox);
    _phaseBox->clear();
    if (!_hasModel) return;
    for (const auto& pm : _model.phases) _phaseBox->addItem(phaseLabelText(pm.phase), static_cast<int>(pm.phase));
    _phaseBox->setCurrentIndex(_phaseBox->findData(static_cast<int>(_phase)));
}

void TreeEditorWidget::_refreshTree() {
    const PhaseModel* pm = _hasModel ? _model.phase(_phase) : nullptr;
    if (!pm) {
        _canvas->clearTree(_hasModel ? tr("This model has no %1 tree.").arg(phaseLabelText(_phase))
                                     : tr("No model loaded. Train or open a model to see its trees."));
        return;
    }
    std::set<int> folded;
    if (const auto it = _folded.find(_phase); it != _folded.end())
        for (const auto& n : pm->tree.nodes)
            if (!n.isLeaf() && it->second.count(n.states)) folded.insert(n.id);
    _canvas->setFoldedNodes(folded);
    _canvas->setTree(pm->tree, tr("%1 tree \u00b7 t_span %2 s \u00b7 %3 nodes, %4 splits")
                                   .arg(phaseLabelText(_phase))
                                   .arg(pm->tSpanSeconds, 0, 'f', 2)
                                   .arg(pm->tree.nodes.size())
                                   .arg(pm->tree.internalNodeCount()));
    _canvas->setSelectedNode(_selected);
    std::optional<PhasePath> path;
    if (_decision)
        if (const PhasePath* p = pathOf(*_decision, _phase)) path = *p;
    _canvas->setPath(path, _identifySettings);
}

void TreeEditorWidget::_refreshInspector() {
    const TreeNode* n = _node(_phase, _selected);
    if (!n) {
        _inspector->clear();
        return;
    }
    _inspector->showNode(_phase, *n, isSubtreeCollapsed(_phase, _selected), _training.count(_phase) != 0,
                         isRetraining());
}

void TreeEditorWidget::_refreshDiff() {
    if (!_hasModel) {
        _diffView->setPlainText(tr("No model."));
        return;
    }
    if (!_deployed) {
        _diffView->setPlainText(tr("No deployed model to compare with."));
        return;
    }
    const QStringList lines = deployedDiff();
    _diffView->setPlainText(lines.isEmpty() ? tr("The trees are the same as the deployed model's.")
                                            : tr("%n change(s) against the deployed model:", nullptr,
                                                 static_cast<int>(lines.size())) +
                                                  QLatin1Char('\n') + lines.join(QLatin1Char('\n')));
}

void TreeEditorWidget::_refreshStatus() {
    if (isRetraining()) return;
    QStringList parts;
    if (!_hasModel) {
        _status->clear();
        return;
    }
    if (_decision) {
        QString d = tr("Trial: %1").arg(stateLabelText(_decision->state));
        if (_decision->uncertain)
            d += _decision->probed ? tr(" (assembly uncertain: probed %1, assembly said %2)")
                                         .arg(_decision->chosenProbe ? phaseLabelText(*_decision->chosenProbe) : QString())
                                         .arg(_decision->assemblyState)
                                   : tr(" (assembly uncertain, no probing)");
        parts << d;
    }
    const QString reason = retrainUnavailableReason();
    if (!reason.isEmpty()) parts << tr("Retraining off: %1.").arg(reason);
    _status->setText(parts.join(QStringLiteral("   ")));
}

void TreeEditorWidget::_updateDirty() {
    const bool dirty = isDirty();
    if (dirty) {
        _dirtyLabel->setText(tr("\u25cf edited"));
        _dirtyLabel->setStyleSheet(QStringLiteral("color: #b35900; font-weight: bold; padding: 0 6px"));
        _dirtyLabel->setToolTip(tr("The trees were edited since the model was opened or deployed"));
    } else {
        _dirtyLabel->setText(_hasModel ? tr("unchanged") : QString());
        _dirtyLabel->setStyleSheet(QStringLiteral("color: #555555; padding: 0 6px"));
        _dirtyLabel->setToolTip(QString());
    }
    if (dirty != _wasDirty) {
        _wasDirty = dirty;
        emit dirtyChanged(dirty);
    }
}

void TreeEditorWidget::_updateActions() {
    const TreeNode* n = _node(_phase, _selected);
    const bool internal = n && !n->isLeaf();
    const bool busy = isRetraining();
    _retrainAction->setEnabled(internal && !busy && _training.count(_phase));
    _lockAction->setEnabled(internal && !busy);
    _lockAction->setChecked(internal && n->locked);
    _collapseAction->setEnabled(internal);
    _collapseAction->setChecked(internal && isSubtreeCollapsed(_phase, _selected));
    _exportAction->setEnabled(_hasModel);
}

// ---- export ---------------------------------------------------------------------------------

bool TreeEditorWidget::exportDot(const QString& path, QString* error) {
    if (!_hasModel) {
        if (error) *error = tr("%1: no model to export").arg(path);
        return false;
    }
    const std::string dot = modelToDot(_model);
    QString reason;
    const bool written = writeFileAtomically(
        path, [&](QIODevice& file, QString&) { return file.write(dot.data(), qint64(dot.size())) == qint64(dot.size()); },
        &reason);
    if (!written && error) *error = QStringLiteral("%1: %2").arg(path, reason);
    return written;
}

bool TreeEditorWidget::exportImage(const QString& path, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("dot") || suffix == QLatin1String("gv")) return exportDot(path, error);
    return exportPicture(
        path, _canvas->contentSize(), [this](QPainter& p, const QSize&) { _canvas->paintContent(p); },
        tr("SnapID %1 tree").arg(phaseLabelText(_phase)), error);
}

void TreeEditorWidget::_exportWithDialog() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    const QString last = settings.value(QStringLiteral("exportPath"), QStringLiteral("tree-%1.png").arg(phaseText(_phase)))
                             .toString();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export tree"), last, tr("PNG image (*.png);;SVG drawing (*.svg);;Graphviz DOT, all trees (*.dot)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("exportPath"), path);
    QString error;
    _status->setText(exportImage(path, &error) ? tr("Exported %1").arg(path) : error);
}

void TreeEditorWidget::_saveSettings() const {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    settings.setValue(QStringLiteral("splitter"), _splitter->saveState());
    settings.setValue(QStringLiteral("fit"), _fitAction->isChecked());
    settings.setValue(QStringLiteral("phase"), phaseText(_phase));
    settings.endGroup();
}

} // namespace snapid::widgets
