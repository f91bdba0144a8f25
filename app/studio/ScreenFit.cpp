// SPDX-License-Identifier: Apache-2.0
#include "ScreenFit.h"

#include <QAbstractScrollArea>
#include <QDockWidget>
#include <QEvent>
#include <QScreen>
#include <QScrollArea>
#include <QTimer>
#include <QWidget>

#include <algorithm>

namespace snapid::studio {

void makeDockScrollable(QDockWidget& dock) {
    QWidget* contents = dock.widget();
    if (!contents || qobject_cast<QAbstractScrollArea*>(contents)) return;
    auto* scroll = new QScrollArea(&dock);
    scroll->setObjectName(dock.objectName() + QStringLiteral("Scroll"));
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setWidget(contents); // takes it out of the dock
    dock.setWidget(scroll);
}

void fitToScreen(QWidget& window) {
    const QScreen* screen = window.screen();
    if (!screen || window.isMaximized() || window.isFullScreen()) return;
    const QRect available = screen->availableGeometry();
    const QRect frame = window.frameGeometry();
    if (available.contains(frame)) return;
    // The frame's decorations (none without a window manager) stay around the smaller geometry.
    const QMargins decorations(window.geometry().left() - frame.left(), window.geometry().top() - frame.top(),
                               frame.right() - window.geometry().right(), frame.bottom() - window.geometry().bottom());
    const QSize size = (available.size() - QSize(decorations.left() + decorations.right(),
                                                  decorations.top() + decorations.bottom()))
                           .boundedTo(window.size())
                           .expandedTo(window.minimumSize());
    window.resize(size);
    QRect fitted = window.frameGeometry();
    fitted.moveLeft(std::clamp(fitted.left(), available.left(), std::max(available.left(), available.right() - fitted.width() + 1)));
    fitted.moveTop(std::clamp(fitted.top(), available.top(), std::max(available.top(), available.bottom() - fitted.height() + 1)));
    window.move(fitted.topLeft());
}

ScreenFitGuard::ScreenFitGuard(QWidget& window) : QObject(&window), _window(window) {
    window.installEventFilter(this);
}

bool ScreenFitGuard::eventFilter(QObject* watched, QEvent* event) {
    if (watched == &_window && !_pending &&
        (event->type() == QEvent::Resize || event->type() == QEvent::Move || event->type() == QEvent::Show)) {
        _pending = true;
        QTimer::singleShot(0, this, [this] {
            _pending = false;
            fitToScreen(_window);
        });
    }
    return QObject::eventFilter(watched, event);
}

} // namespace snapid::studio
