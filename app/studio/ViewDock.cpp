// SPDX-License-Identifier: Apache-2.0
#include "ViewDock.h"

#include <QEvent>

namespace snapid::studio {

ViewDock::ViewDock(const QString& objectName, QWidget* parent) : QDockWidget(parent) {
    setObjectName(objectName);
    setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
}

void ViewDock::setDocuments(const snapid::Dataset*, const snapid::Model*) {}
void ViewDock::appendTrials(const snapid::Dataset& dataset, std::size_t, const snapid::Model* model) {
    setDocuments(&dataset, model);
}
void ViewDock::setExcludedTrials(const QSet<QString>&) {}
void ViewDock::setNode(snapid::Phase, int) {}
void ViewDock::showSnapshot(const CellSnapshot&) {}
void ViewDock::liveTrialStarted() {}

void ViewDock::liveTrialRecorded(const snapid::cell::RecordedTrial&) {}

bool ViewDock::exportImage(const QString& path) {
    return widget() && widget()->grab().save(path);
}

QImage ViewDock::renderImage() {
    return widget() ? widget()->grab().toImage() : QImage();
}

void ViewDock::resetViewLayout() {}

void ViewDock::setView(QWidget* view) { setWidget(view); }

void ViewDock::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QDockWidget::changeEvent(event);
}

} // namespace snapid::studio
