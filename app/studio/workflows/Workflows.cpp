#include "workflows/Workflows.h"

#include "MainWindow.h"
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
    installRunWorkflow(window);
}

} // namespace snapid::studio
