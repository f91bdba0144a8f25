// SPDX-License-Identifier: Apache-2.0
// Dock titles shown as written. QDockWidget copies its title into its toggle action's text and
// QMainWindow into the tab of a tabified dock, where a '&' ("Retrain & Deploy") becomes a mnemonic:
// the action loses it, the tab underlines the space after it ("Retrain _Deploy") and elides.
#pragma once

class QDockWidget;
class QMainWindow;

namespace snapid::studio {

/// The dock's toggle action shows its title with every '&' kept, now and after each title change.
void keepTitleAmpersands(QDockWidget& dock);

/// The tabs of `window`'s tabified docks show their titles with every '&' kept, whenever
/// QMainWindow sets them again (on each change of the dock layout).
void keepTabAmpersands(QMainWindow& window);

} // namespace snapid::studio
