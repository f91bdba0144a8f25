// SPDX-License-Identifier: Apache-2.0
// The tree editor's edits: forced splits, moved states and regrown subtrees (off the GUI thread), locks and folds, and their undo.
#include "treeeditor/TreeEditorWidget.h"

#include "treeeditor/SubtreeRetrainer.h"
#include "treeeditor/TreeEditCommands.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeDiff.h"

#include "common/StateText.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QUndoStack>

#include <algorithm>

namespace snapid::widgets {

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
    job.training = _trials; // the whole training set: the edited model is recalibrated on it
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
        const EditRecalibration& c = result.calibration;
        const PhaseModel* edited = result.after->phase(_jobPhase);
        if (c.recalibrated && edited && edited->calibration)
            message = tr("%1: done, the trees recalibrated on %2 folds").arg(_jobText).arg(edited->calibration->folds);
        else if (!c.line.empty())
            message = tr("%1: done; the calibration describes the tree before the edit (%2)")
                          .arg(_jobText, QString::fromStdString(c.why));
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
    if (!_decisionTrial.isEmpty()) _followCurrentTrial(); // the trial's path in the edited trees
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

} // namespace snapid::widgets
