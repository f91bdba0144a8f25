// SPDX-License-Identifier: Apache-2.0
// The run-and-recover workflow: the Run dock (Cell ▸ Run Insertion…).
#pragma once

namespace snapid::studio {

class WorkflowContext;
class WorkflowHost;
class WorkflowViews;

/// Adds the "runPanel" dock and the "runInsertionAction" (Cell menu, Ctrl+Shift+I) to `host`;
/// the panel works on `context` and `views` only.
void installRunWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views);

} // namespace snapid::studio
