// SPDX-License-Identifier: Apache-2.0
#include "workflows/Workflows.h"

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
    // The workflows' narrow view of the window: documents, cell, view actions and where their
    // docks and actions go.
    auto* context = new MainWindowContext(window);
    installCameraWorkflow(*context, *context, *context);
    installRetrainWorkflow(*context, *context);
    installCollectionWorkflow(*context, *context, *context);
    installRunWorkflow(*context, *context, *context);

    // The path a new user follows, on the toolbar in its order: Collect -> Train -> Run.
    if (QToolBar* bar = context->toolBar()) {
        bar->addSeparator();
        for (const char* name : {"collectDataAction", "retrainDeployAction", "runInsertionAction"})
            if (auto* action = context->window()->findChild<QAction*>(QLatin1String(name))) bar->addAction(action);
    }
    installStartChecklist(*context, *context);
}

} // namespace snapid::studio
