// SPDX-License-Identifier: Apache-2.0
#include "WheelFocusGuard.h"

#include <QAbstractSpinBox>
#include <QEvent>
#include <QWheelEvent>

namespace snapid::studio {

bool WheelFocusGuard::eventFilter(QObject* watched, QEvent* event) {
    auto* box = qobject_cast<QAbstractSpinBox*>(watched);
    if (!box) return QObject::eventFilter(watched, event);
    if (event->type() == QEvent::Polish && box->focusPolicy() == Qt::WheelFocus)
        box->setFocusPolicy(Qt::StrongFocus); // the wheel does not take the focus either
    if (event->type() == QEvent::Wheel && !box->hasFocus()) {
        // Not delivered to the box and ignored: the application passes it on to the parents, so a
        // scroll area around the box scrolls.
        event->ignore();
        return true;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace snapid::studio
