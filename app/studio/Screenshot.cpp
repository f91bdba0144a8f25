// SPDX-License-Identifier: Apache-2.0
#include "Screenshot.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include <QCoreApplication>
#include <QImageWriter>
#include <QPixmap>
#include <QStringList>

namespace snapid::studio {

namespace {
// Free functions have no tr() of their own: this gives them one context that lupdate sees too.
struct ScreenshotText {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::Screenshot)
};
} // namespace

QString writeScreenshot(MainWindow& window, const QString& viewName, const QString& file) {
    QWidget* target = &window;
    if (!viewName.isEmpty()) {
        ViewDock* dock = window.dock(viewName);
        if (!dock) {
            QStringList names;
            for (const ViewDock* d : window.docks()) names << d->objectName();
            return ScreenshotText::tr("--view %1: no such view (the views are %2)").arg(viewName, names.join(QStringLiteral(", ")));
        }
        if (dock->isHidden()) return ScreenshotText::tr("--view %1: the view is hidden in the saved layout").arg(viewName);
        target = dock;
    }
    const QPixmap pixmap = target->grab();
    if (pixmap.isNull()) return ScreenshotText::tr("%1: nothing was rendered").arg(viewName.isEmpty() ? ScreenshotText::tr("the window") : viewName);
    QImageWriter writer(file, "png");
    if (!writer.write(pixmap.toImage())) return ScreenshotText::tr("%1: cannot write the PNG (%2)").arg(file, writer.errorString());
    return {};
}

} // namespace snapid::studio
