// SPDX-License-Identifier: Apache-2.0
// The tree editor's views brought up to date: phase box, drawing with the decision's path, inspector, diff, status, actions.
#include "treeeditor/TreeEditorWidget.h"

#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeNodeInspector.h"

#include "common/PhaseText.h"
#include "common/StateText.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>

namespace snapid::widgets {

namespace {

const PhasePath* pathOf(const Decision& d, Phase p) {
    switch (p) {
    case Phase::Assembly: return &d.assembly;
    case Phase::ProbePx: return d.probePx ? &*d.probePx : nullptr;
    case Phase::ProbeNx: return d.probeNx ? &*d.probeNx : nullptr;
    }
    return nullptr;
}

} // namespace

// ---- views ----------------------------------------------------------------------------------

void TreeEditorWidget::_refreshPhaseBox() {
    const QSignalBlocker block(_phaseBox);
    _phaseBox->clear();
    if (!_hasModel) return;
    for (const auto& pm : _model.phases) _phaseBox->addItem(phaseLabelText(pm.phase), static_cast<int>(pm.phase));
    _phaseBox->setCurrentIndex(_phaseBox->findData(static_cast<int>(_phase)));
    // The tool bar keeps a widget's first size: without this the combo stays as wide as when it
    // was empty and shows "assembl" in a narrow dock.
    _phaseBox->setMinimumWidth(_phaseBox->sizeHint().width());
}

void TreeEditorWidget::_refreshTree() {
    const PhaseModel* pm = _hasModel ? _model.phase(_phase) : nullptr;
    if (!pm) {
        _canvas->clearTree(_hasModel ? tr("This model has no %1 tree.").arg(phaseLabelText(_phase))
                                     : tr("No model loaded. Train or open a model to see its trees."));
        _treeTitle->clear();
        _treeTitle->hide();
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
    _treeTitle->setText(_canvas->title());
    _treeTitle->show();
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
                                         .arg(_decision->chosenProbe ? phaseLabelText(*_decision->chosenProbe)
                                                                    : tr("both directions")) // the fused policy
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

} // namespace snapid::widgets
