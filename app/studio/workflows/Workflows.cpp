// SPDX-License-Identifier: Apache-2.0
#include "workflows/Workflows.h"

#include "MainWindow.h"
#include "MainWindowContext.h"
#include "StartChecklist.h"
#include "workflows/camera/CameraWorkflow.h"
#include "workflows/collection/CollectionWorkflow.h"
#include "workflows/retrain/RetrainWorkflow.h"
#include "workflows/run/RunWorkflow.h"

#include <QAction>
#include <QToolBar>

namespace snapid::studio {

void installWorkflows(MainWindow& window) {
    (void)window; // each workflow adds its install call here
    // The workflows' narrow view of the window (the collection and run workflows so far; the
    // others still take it).
    auto* context = new MainWindowContext(window);
    installCameraWorkflow(window);
    installRetrainWorkflow(window);
    installCollectionWorkflow(*context, *context, *window.cellMenu(), *window.stopAction());
    installRunWorkflow(window, *context);

    // The path a new user follows, on the toolbar in its order: Collect -> Train -> Run.
    if (QToolBar* bar = window.mainToolBar()) {
        bar->addSeparator();
        for (const char* name : {"collectDataAction", "retrainDeployAction", "runInsertionAction"})
            if (auto* action = window.findChild<QAction*>(QLatin1String(name))) bar->addAction(action);
    }
    installStartChecklist(window);
}

} // namespace snapid::studio
