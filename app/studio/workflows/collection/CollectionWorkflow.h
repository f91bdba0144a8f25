// SPDX-License-Identifier: Apache-2.0
// The guided collection workflow: Cell ▸ Collect Data… (the wizard), the operator part supply of
// a real cell, and the offer to resume an unfinished campaign when a project opens.
#pragma once

class QObject;

namespace snapid::studio {

class OperatorPartSupply;
class WorkflowContext;
class WorkflowHost;
class WorkflowViews;

/// Adds the action "collectDataAction" to the host's Cell menu, sets the session's operator part
/// supply (cancelled by the host's Stop action) and watches projectChanged for campaigns with
/// trials still to run. The workflow is a child of `context`; its dialogs and wizard belong to
/// the host's window.
void installCollectionWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views);

/// The operator part supply the workflow gave the cell session (nullptr before install); `root`
/// is the window or the context the workflow was installed on.
OperatorPartSupply* collectionPartSupply(QObject& root);

} // namespace snapid::studio
