// SPDX-License-Identifier: Apache-2.0
#include "common/FocusUndoGroup.h"

#include <QApplication>
#include <QUndoStack>
#include <QWidget>

namespace snapid::widgets {

FocusUndoGroup::FocusUndoGroup(QObject* parent) : QUndoGroup(parent) {
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) { followFocus(now); });
}

void FocusUndoGroup::setDefaultStack(QUndoStack* stack) {
    if (stack && !stacks().contains(stack)) addStack(stack);
    _default = stack;
    followFocus(QApplication::focusWidget());
}

void FocusUndoGroup::addScopedStack(QUndoStack* stack, QWidget* scope) {
    if (!stack || !scope) return;
    if (!stacks().contains(stack)) addStack(stack);
    _scoped.emplace_back(stack, scope);
    followFocus(QApplication::focusWidget());
}

void FocusUndoGroup::followFocus(QWidget* widget) {
    if (widget && (widget->window()->windowFlags() & Qt::Popup) == Qt::Popup) return;
    QUndoStack* active = _default;
    for (const auto& [stack, scope] : _scoped)
        if (stack && scope && widget && (widget == scope || scope->isAncestorOf(widget))) active = stack;
    if (active) setActiveStack(active);
}

} // namespace snapid::widgets
