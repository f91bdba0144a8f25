// SPDX-License-Identifier: Apache-2.0
// The run-and-recover workflow: the Run dock (Cell ▸ Run Insertion…).
#pragma once

namespace snapid::studio {

class MainWindow;
class MainWindowContext;

/// Adds the "runPanel" dock and the "runInsertionAction" (Cell menu, Ctrl+Shift+I) to `window`;
/// the panel works on `context` only.
void installRunWorkflow(MainWindow& window, MainWindowContext& context);

} // namespace snapid::studio
