// SPDX-License-Identifier: Apache-2.0
// The guided collection workflow: Cell ▸ Collect Data… (the wizard), the operator part supply of
// a real cell, and the offer to resume an unfinished campaign when a project opens.
#pragma once

namespace snapid::studio {

class MainWindow;
class OperatorPartSupply;

/// Adds the action "collectDataAction" to the Cell menu, sets the session's operator part supply
/// and watches projectChanged for campaigns with trials still to run.
void installCollectionWorkflow(MainWindow& window);

/// The operator part supply the workflow gave the window's cell session (nullptr before install).
OperatorPartSupply* collectionPartSupply(MainWindow& window);

} // namespace snapid::studio
