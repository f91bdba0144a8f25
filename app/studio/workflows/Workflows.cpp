#include "workflows/Workflows.h"

#include "MainWindow.h"

namespace snapid::studio {

void installWorkflows(MainWindow& window) {
    (void)window; // each workflow adds its install call here
}

} // namespace snapid::studio
