// SPDX-License-Identifier: Apache-2.0
#include "workflows/camera/CameraWorkflow.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include "camera/CameraSource.h"
#include "camera/CameraView.h"
#include "trialbrowser/TrialBrowserWidget.h"

#include <QCoreApplication>
#include <QDockWidget>
#include <QEvent>
#include <QMenu>
#include <QPointer>

namespace snapid::studio {

namespace {

using snapid::widgets::CameraSource;
using snapid::widgets::CameraView;

class CameraDock final : public QDockWidget {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::CameraDock)

public:
    explicit CameraDock(QWidget* parent) : QDockWidget(parent) {
        setObjectName(QStringLiteral("camera"));
        _view = new CameraView(this);
        setWidget(_view);
        retranslateUi();
    }
    CameraView* view() const { return _view; }

protected:
    void changeEvent(QEvent* event) override {
        if (event->type() == QEvent::LanguageChange) retranslateUi();
        QDockWidget::changeEvent(event);
    }

private:
    void retranslateUi() {
        setWindowTitle(tr("Camera"));
        toggleViewAction()->setToolTip(tr("Shows the camera: a device, a stream or a video file"));
    }
    CameraView* _view = nullptr;
};

/// The open dataset's folder, empty when none is open.
QString activeDatasetFolder(const MainWindow& window) {
    const Project* project = window.project();
    if (!project || project->activeDataset().empty() || !window.dataset()) return {};
    return QString::fromStdString(project->datasetFolder(project->activeDataset()).string());
}

} // namespace

void installCameraWorkflow(MainWindow& window) {
    auto* dock = new CameraDock(&window);
    window.addWorkflowDock(dock, Qt::RightDockWidgetArea);
    dock->hide(); // a virtual cell has no camera: shown on demand
    if (QMenu* cell = window.cellMenu()) {
        cell->addSeparator();
        cell->addAction(dock->toggleViewAction());
    }

    CameraView* view = dock->view();
    view->setSelection(&window.selection());

    // While frames arrive, a trial's snapshot is the camera's; otherwise the window falls back
    // to the 3-D viewer's render (the virtual cell's picture of the trial).
    QPointer<CameraSource> source = view->source();
    QObject::connect(source, &CameraSource::stateChanged, &window, [&window, source](CameraSource::State state) {
        if (state == CameraSource::State::Playing)
            window.setTrialSnapshotSource([source] { return source && source->isOpen() ? source->latestFrame() : QImage(); });
        else
            window.setTrialSnapshotSource({});
    });

    // Snapshots go into the open dataset. The trial browser shows them: it is told the folder
    // here until its dock does so itself, and re-reads after a snapshot was stored.
    auto browser = [&window]() -> snapid::widgets::TrialBrowserWidget* {
        ViewDock* trials = window.dock(QStringLiteral("trialBrowser"));
        return trials ? trials->findChild<snapid::widgets::TrialBrowserWidget*>() : nullptr;
    };
    auto followProject = [&window, view, browser] {
        const QString folder = activeDatasetFolder(window);
        view->setDatasetFolder(folder);
        if (auto* trials = browser()) trials->setDatasetFolder(folder);
    };
    QObject::connect(&window, &MainWindow::projectChanged, view, followProject);
    QObject::connect(view, &CameraView::snapshotStored, view, [browser](const QString&, const QString& path) {
        if (auto* trials = browser(); trials && !trials->datasetFolder().isEmpty() &&
                                       path.startsWith(trials->datasetFolder()))
            trials->setDatasetFolder(trials->datasetFolder()); // re-reads the snapshot files
    });
    followProject();
}

} // namespace snapid::studio
