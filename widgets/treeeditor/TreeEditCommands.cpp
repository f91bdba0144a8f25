// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/TreeEditCommands.h"

#include "treeeditor/TreeEditorWidget.h"

namespace snapid::widgets {

ModelEditCommand::ModelEditCommand(TreeEditorWidget* editor, const QString& text, Model before,
                                   quint64 beforeRevision, Model after, quint64 afterRevision, Phase phase,
                                   std::vector<int> focusStates)
    : QUndoCommand(text), _editor(editor), _before(std::move(before)), _after(std::move(after)),
      _beforeRevision(beforeRevision), _afterRevision(afterRevision), _phase(phase),
      _focusStates(std::move(focusStates)) {}

void ModelEditCommand::undo() { _editor->_restoreModel(_before, _beforeRevision, _phase, _focusStates); }

void ModelEditCommand::redo() { _editor->_restoreModel(_after, _afterRevision, _phase, _focusStates); }

FoldCommand::FoldCommand(TreeEditorWidget* editor, const QString& text, Phase phase, std::vector<int> nodeStates,
                         bool folded)
    : QUndoCommand(text), _editor(editor), _phase(phase), _nodeStates(std::move(nodeStates)), _folded(folded) {}

void FoldCommand::undo() { _editor->_setFolded(_phase, _nodeStates, !_folded); }

void FoldCommand::redo() { _editor->_setFolded(_phase, _nodeStates, _folded); }

} // namespace snapid::widgets
