// SPDX-License-Identifier: Apache-2.0
// The "Getting started" dock: the path from a first start to a recovery, Project -> Collect ->
// Train -> Run, each step with its button (the window's own actions) and a tick once it is done.
// Shown at a first start (no recent project); View menu otherwise.
#pragma once

class QDockWidget;

namespace snapid::studio {

class MainWindow;

/// Adds the dock (objectName "startChecklist") to the window; call after the workflows installed.
QDockWidget* installStartChecklist(MainWindow& window);

} // namespace snapid::studio
