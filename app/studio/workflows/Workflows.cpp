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

    // The path a new user follows, on the toolbar in its order right after Stop: Collect -> Train
    // -> Run. Run One Trial (a trial recorded nowhere, for watching the cell) comes after them.
    if (QToolBar* bar = context->toolBar()) {
        QAction* before = context->window()->findChild<QAction*>(QStringLiteral("runTrialAction"));
        if (!bar->actions().contains(before)) before = nullptr; // appended then
        for (const char* name : {"collectDataAction", "retrainDeployAction", "runInsertionAction"})
            if (auto* action = context->window()->findChild<QAction*>(QLatin1String(name))) bar->insertAction(before, action);
        bar->insertSeparator(before);
    }
    installStartChecklist(*context, *context);
}

} // namespace snapid::studio
