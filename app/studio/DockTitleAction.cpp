// SPDX-License-Identifier: Apache-2.0
#include "DockTitleAction.h"

#include <QAction>
#include <QDockWidget>

namespace snapid::studio {

namespace {
void showTitle(QDockWidget& dock, QString title) {
    dock.toggleViewAction()->setText(title.replace(QLatin1Char('&'), QStringLiteral("&&")));
}
} // namespace

void keepTitleAmpersands(QDockWidget& dock) {
    // windowTitleChanged comes after the dock's own update of the action: this text wins.
    QObject::connect(&dock, &QWidget::windowTitleChanged, &dock, [&dock](const QString& title) { showTitle(dock, title); });
    showTitle(dock, dock.windowTitle());
}

} // namespace snapid::studio
