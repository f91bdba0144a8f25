// SPDX-License-Identifier: Apache-2.0
// The guided collection workflow: Cell ▸ Collect Data… (the wizard), the operator part supply of
// a real cell, and the offer to resume an unfinished campaign when a project opens.
#pragma once

class QAction;
class QMenu;
class QObject;

namespace snapid::studio {

class OperatorPartSupply;
class WorkflowContext;
class WorkflowViews;

/// Adds the action "collectDataAction" to `cellMenu`, sets the session's operator part supply
/// (cancelled by `stopAction`) and watches projectChanged for campaigns with trials still to run.
/// The workflow is a child of `context` and works on it and `views` only.
void installCollectionWorkflow(WorkflowContext& context, WorkflowViews& views, QMenu& cellMenu, QAction& stopAction);

/// The operator part supply the workflow gave the cell session (nullptr before install); `root`
/// is the window or the context the workflow was installed on.
OperatorPartSupply* collectionPartSupply(QObject& root);

} // namespace snapid::studio
