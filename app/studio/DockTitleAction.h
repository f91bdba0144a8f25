// SPDX-License-Identifier: Apache-2.0
// A dock's toggle action in the View menu shows its title as written: QDockWidget copies the title
// into the action's text, where a '&' ("Retrain & Deploy") becomes a mnemonic and disappears.
#pragma once

class QDockWidget;

namespace snapid::studio {

/// The dock's toggle action shows its title with every '&' kept, now and after each title change.
void keepTitleAmpersands(QDockWidget& dock);

} // namespace snapid::studio
