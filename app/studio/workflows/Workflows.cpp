// SPDX-License-Identifier: Apache-2.0
#include "workflows/Workflows.h"

#include "MainWindow.h"
#include "MainWindowContext.h"
#include "workflows/camera/CameraWorkflow.h"
#include "workflows/collection/CollectionWorkflow.h"
#include "workflows/retrain/RetrainWorkflow.h"
#include "workflows/run/RunWorkflow.h"

namespace snapid::studio {

void installWorkflows(MainWindow& window) {
    (void)window; // each workflow adds its install call here
    installCameraWorkflow(window);
    installRetrainWorkflow(window);
    installCollectionWorkflow(window);
    // The workflows' narrow view of the window (the run workflow so far; the others still take it).
    auto* context = new MainWindowContext(window);
    installRunWorkflow(window, *context);
}

} // namespace snapid::studio
