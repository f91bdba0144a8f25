// SPDX-License-Identifier: Apache-2.0
// One Edit > Undo for the window's undo stack and the views' own (the tree editor's edits).
#pragma once

#include <QPointer>
#include <QUndoGroup>

#include <utility>
#include <vector>

class QUndoStack;
class QWidget;

namespace snapid::widgets {

/// A QUndoGroup whose active stack follows the keyboard focus: the stack of the view that holds
/// the focus (addScopedStack), else the default stack. The group's undo and redo actions (the
/// window's Edit menu and its Ctrl+Z / Ctrl+Shift+Z) thus reach every stack, and no view needs a
/// shortcut of its own that would overlap the window's.
class FocusUndoGroup : public QUndoGroup {
    Q_OBJECT
public:
    explicit FocusUndoGroup(QObject* parent = nullptr);

    /// The stack that is active outside every scope (the window's).
    void setDefaultStack(QUndoStack* stack);
    /// `stack` is active while the focus is in `scope` or one of its children.
    void addScopedStack(QUndoStack* stack, QWidget* scope);

    /// Activates the stack for a focus on `widget` (called on every focus change; popups such as
    /// the opened Edit menu keep the stack the focus had before).
    void followFocus(QWidget* widget);

private:
    QPointer<QUndoStack> _default;
    std::vector<std::pair<QPointer<QUndoStack>, QPointer<QWidget>>> _scoped;
};

} // namespace snapid::widgets
