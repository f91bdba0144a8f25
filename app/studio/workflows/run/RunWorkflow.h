// The run-and-recover workflow: the Run dock (Cell ▸ Run Insertion…).
#pragma once

namespace snapid::studio {

class MainWindow;

/// Adds the "runPanel" dock and the "runInsertionAction" (Cell menu, Ctrl+Shift+I) to `window`.
void installRunWorkflow(MainWindow& window);

} // namespace snapid::studio
