// SPDX-License-Identifier: Apache-2.0
#include "workflows/run/RunWorkflow.h"

#include "workflows/WorkflowContext.h"
#include "workflows/run/RunPanel.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>

namespace snapid::studio {

void installRunWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views) {
    auto* dock = new QDockWidget(host.window());
    dock->setObjectName(QStringLiteral("runPanel"));
    dock->setWindowTitle(QObject::tr("Run"));
    auto* panel = new run::RunPanel(context, views, dock);
    dock->setWidget(panel);
    // With the tree editor's row, the widest: the panel sets its runs beside its controls there.
    dock->setProperty(kTabbedWithProperty, QStringLiteral("treeEditor"));
    host.addDock(dock, Qt::RightDockWidgetArea);
    dock->hide(); // shown on demand; a saved layout may show it

    auto* action = new QAction(QObject::tr("Run Insertion…"), host.window());
    action->setObjectName(QStringLiteral("runInsertionAction"));
    action->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
    action->setToolTip(QObject::tr("Show the Run dock: insert at an offset, see the decision and the recovery plan"));
    QObject::connect(action, &QAction::triggered, dock, [dock, panel] {
        dock->show();
        dock->raise();
        panel->setFocus();
    });
    if (QMenu* cell = host.cellMenu()) cell->addAction(action);
}

} // namespace snapid::studio
