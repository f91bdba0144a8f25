#include "Screenshot.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include <QCoreApplication>
#include <QImageWriter>
#include <QPixmap>
#include <QStringList>

namespace snapid::studio {

QString writeScreenshot(MainWindow& window, const QString& viewName, const QString& file) {
    const auto tr = [](const char* text) { return QCoreApplication::translate("Screenshot", text); };
    QWidget* target = &window;
    if (!viewName.isEmpty()) {
        ViewDock* dock = window.dock(viewName);
        if (!dock) {
            QStringList names;
            for (const ViewDock* d : window.docks()) names << d->objectName();
            return tr("--view %1: no such view (the views are %2)").arg(viewName, names.join(QStringLiteral(", ")));
        }
        if (dock->isHidden()) return tr("--view %1: the view is hidden in the saved layout").arg(viewName);
        target = dock;
    }
    const QPixmap pixmap = target->grab();
    if (pixmap.isNull()) return tr("%1: nothing was rendered").arg(viewName.isEmpty() ? tr("the window") : viewName);
    QImageWriter writer(file, "png");
    if (!writer.write(pixmap.toImage())) return tr("%1: cannot write the PNG (%2)").arg(file, writer.errorString());
    return {};
}

} // namespace snapid::studio
