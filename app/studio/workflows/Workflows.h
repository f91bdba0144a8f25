// SPDX-License-Identifier: Apache-2.0
// The Studio's workflows (guided collection, retrain and deploy, run and recover, camera): each
// installs its actions, menus and docks on the window, which only calls installWorkflows().
#pragma once

namespace snapid::studio {

class MainWindow;

/// Called once by the window's constructor, after its docks, menus and tool bar exist and
/// before the saved layout is restored. The workflows get the window's narrow context
/// (MainWindowContext), not the window.
void installWorkflows(MainWindow& window);

} // namespace snapid::studio
