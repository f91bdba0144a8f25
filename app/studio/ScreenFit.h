// SPDX-License-Identifier: Apache-2.0
// Keeps the main window on its screen: a dock whose contents need more room than there is scrolls
// instead of growing the window, and a window that grew or was restored past its screen's available
// area is moved and shrunk back into it.
#pragma once

#include <QObject>

class QDockWidget;
class QWidget;

namespace snapid::studio {

/// Puts the dock's contents into a scroll area (unless they scroll already): the dock's minimum
/// size becomes small, so showing it never needs a larger window.
void makeDockScrollable(QDockWidget& dock);

/// Moves and shrinks `window` (a top-level widget) into its screen's available geometry.
void fitToScreen(QWidget& window);

/// Fits the watched top-level window to its screen after every resize or move (queued, so the
/// layout has settled).
class ScreenFitGuard : public QObject {
public:
    explicit ScreenFitGuard(QWidget& window);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget& _window;
    bool _pending = false;
};

} // namespace snapid::studio
