// SPDX-License-Identifier: Apache-2.0
// Where the collection wizard opens: beside the live views (the 3-D viewer and the F/T plot), never
// over them, so that the user watches each trial as it is collected; within the screen.
#pragma once

#include <QMargins>
#include <QRect>
#include <QSize>

#include <optional>

class QWidget;

namespace snapid::studio {

class WorkflowViews;

/// The frame (decorations included) for a window of at least `minimum` and at most `preferred`
/// size that does not meet `live` (global coordinates): below, left of, right of or above it,
/// within `screen`, in the free region that gives the largest window; nullopt when none is free
/// enough. Below and above, it is centred under the live views (over the views beneath them).
std::optional<QRect> placementBeside(const QRect& live, const QRect& window, const QRect& screen, QSize minimum,
                                     QSize preferred);

/// Moves and sizes `wizard` (a top-level window) beside the live views of `mainWindow`. Before it
/// is shown its frame and minimum size are estimates (the main window's decorations, its pages not
/// laid out yet); called again once it is shown, it places it by its measured frame and minimum. When no region beside them has room, the live views' row gives up the height the
/// wizard needs below it (at most half of theirs); returns that height (0: none), for the caller to
/// give back when the wizard closes. Without room even so, Qt places the wizard.
int placeBesideLiveViews(QWidget& wizard, WorkflowViews& views, const QWidget& mainWindow);

} // namespace snapid::studio
