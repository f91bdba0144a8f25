// SPDX-License-Identifier: Apache-2.0
// The tree editor's undoable edits: a model edit stores the whole model before and after (so undo
// and redo restore it exactly, byte for byte in its JSON), a fold only the drawing's state.
#pragma once

#include "method/Model.h"

#include <QUndoCommand>

#include <vector>

namespace snapid::widgets {

class TreeEditorWidget;

/// Any edit of the model: a split chosen, a state moved, a subtree retrained, a lock toggled.
class ModelEditCommand : public QUndoCommand {
public:
    /// `focusStates`: the state set of the edited node, selected again after undo and redo.
    ModelEditCommand(TreeEditorWidget* editor, const QString& text, Model before, quint64 beforeRevision,
                     Model after, quint64 afterRevision, Phase phase, std::vector<int> focusStates);
    void undo() override;
    void redo() override;

private:
    TreeEditorWidget* _editor;
    Model _before;
    Model _after;
    quint64 _beforeRevision;
    quint64 _afterRevision;
    Phase _phase;
    std::vector<int> _focusStates;
};

/// Collapse or expand a subtree in the drawing; the model does not change.
class FoldCommand : public QUndoCommand {
public:
    FoldCommand(TreeEditorWidget* editor, const QString& text, Phase phase, std::vector<int> nodeStates, bool folded);
    void undo() override;
    void redo() override;

private:
    TreeEditorWidget* _editor;
    Phase _phase;
    std::vector<int> _nodeStates;
    bool _folded;
};

} // namespace snapid::widgets
