// SPDX-License-Identifier: Apache-2.0
#include "workflows/camera/CameraWorkflow.h"

#include "workflows/WorkflowContext.h"

#include "camera/CameraSource.h"
#include "camera/CameraView.h"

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
QString activeDatasetFolder(WorkflowContext& context) {
    const snapid::project::Project* project = context.project();
    if (!project || project->activeDataset().empty() || !context.dataset()) return {};
    return QString::fromStdString(project->datasetFolder(project->activeDataset()).string());
}

} // namespace

void installCameraWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views) {
    auto* dock = new CameraDock(host.window());
    host.addDock(dock, Qt::RightDockWidgetArea);
    dock->hide(); // a virtual cell has no camera: shown on demand
    if (QMenu* cell = host.cellMenu()) {
        cell->addSeparator();
        cell->addAction(dock->toggleViewAction());
    }

    CameraView* view = dock->view();
    view->setSelection(&context.selection());

    // While frames arrive, a trial's snapshot is the camera's; otherwise the window falls back
    // to the 3-D viewer's render (the virtual cell's picture of the trial). The connections end
    // with the context (the window's, which `views` is too).
    QPointer<CameraSource> source = view->source();
    QObject::connect(source, &CameraSource::stateChanged, &context, [&views, source](CameraSource::State state) {
        if (state == CameraSource::State::Playing)
            views.setTrialSnapshotSource([source] { return source && source->isOpen() ? source->latestFrame() : QImage(); });
        else
            views.setTrialSnapshotSource({});
    });

    // Snapshots go into the open dataset; the trial browser (which follows the dataset itself)
    // re-reads after one was stored there.
    auto followProject = [&context, view] { view->setDatasetFolder(activeDatasetFolder(context)); };
    QObject::connect(&context, &WorkflowContext::projectChanged, view, followProject);
    QObject::connect(view, &CameraView::snapshotStored, &context,
                     [&views](const QString&, const QString& path) { views.trialImageStored(path); });
    followProject();
}

} // namespace snapid::studio
