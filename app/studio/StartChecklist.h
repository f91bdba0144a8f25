// SPDX-License-Identifier: Apache-2.0
// The "Getting started" dock: the path from a first start to a recovery, Project -> Collect ->
// Train -> Run, each step with its button (the window's own actions) and a tick once it is done.
// Shown at a first start (no recent project); View menu otherwise.
#pragma once

class QDockWidget;

namespace snapid::studio {

class WorkflowContext;
class WorkflowHost;

/// Adds the dock (objectName "startChecklist") to `host`'s window, its steps' buttons the
/// window's actions; call after the workflows installed.
QDockWidget* installStartChecklist(WorkflowHost& host, WorkflowContext& context);

} // namespace snapid::studio
