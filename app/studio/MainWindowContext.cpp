// SPDX-License-Identifier: Apache-2.0
#include "MainWindowContext.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include "partviewer/PartViewerWidget.h"
#include "treeeditor/TreeEditorWidget.h"
#include "scorescatter/ScoreScatterWidget.h"
#include "trialbrowser/TrialBrowserWidget.h"

#include <QAction>
#include <QLayout>

#include <utility>

namespace snapid::studio {

namespace {

template <class W>
W* viewOf(MainWindow& window, const char* dockName) {
    ViewDock* dock = window.dock(QString::fromLatin1(dockName));
    return dock ? dock->findChild<W*>() : nullptr;
}

} // namespace

MainWindowContext::MainWindowContext(MainWindow& window) : WorkflowContext(&window), _window(window) {
    connect(&_window, &MainWindow::projectChanged, this, &WorkflowContext::projectChanged);
    connect(&_window, &MainWindow::datasetChanged, this, &WorkflowContext::datasetChanged);
    connect(&_window, &MainWindow::modelChanged, this, &WorkflowContext::modelChanged);
    if (ViewDock* tree = _window.dock(QStringLiteral("treeEditor")))
        connect(tree, &ViewDock::modelEdited, this, &WorkflowContext::modelEdited);
}

snapid::project::Project* MainWindowContext::project() { return _window.project(); }
const snapid::Model* MainWindowContext::model() const { return _window.model(); }
CellSession& MainWindowContext::cellSession() { return _window.cellSession(); }
snapid::widgets::TrialSelection& MainWindowContext::selection() { return _window.selection(); }
bool MainWindowContext::reloadDataset() { return _window.reloadDataset(); }
const snapid::Dataset* MainWindowContext::dataset() const { return _window.dataset(); }
bool MainWindowContext::saveProject() { return _window.saveProject(); }
const QSet<QString>& MainWindowContext::excludedTrials() const { return _window.excludedTrials().ids(); }
bool MainWindowContext::reloadModel() { return _window.reloadModel(); }
void MainWindowContext::showDataset(const std::string& name, snapid::Dataset dataset) { _window.showDataset(name, std::move(dataset)); }

void MainWindowContext::liveTrialStarted() {
    for (ViewDock* d : _window.docks()) d->liveTrialStarted();
}

void MainWindowContext::showDecision(const snapid::Decision& decision, const snapid::IdentifySettings& settings) {
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->setDecision(decision, settings);
}

void MainWindowContext::showCurrentTrial(const snapid::Trial& trial) {
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) scatter->setCurrentTrial(trial);
}

void MainWindowContext::clearDecision() {
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->clearDecision();
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) scatter->clearCurrentTrial();
}

void MainWindowContext::showToolPath(const std::vector<snapid::cell::TaskPose>& path) {
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) viewer->setRecoveryPath(path);
}

void MainWindowContext::showReplayPose(const std::array<double, 6>& jointAngles, const snapid::cell::TaskPose& tcp) {
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) {
        viewer->setLiveTrialRunning(true);
        viewer->setJointAngles(jointAngles);
        viewer->setPartPose(tcp);
    }
}

void MainWindowContext::endReplay() {
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) viewer->setLiveTrialRunning(false);
}

void MainWindowContext::setTrialSnapshotSource(std::function<QImage()> source) {
    _window.setTrialSnapshotSource(std::move(source));
}

void MainWindowContext::trialImageStored(const QString& path) {
    auto* trials = viewOf<snapid::widgets::TrialBrowserWidget>(_window, "trialBrowser");
    if (trials && !trials->datasetFolder().isEmpty() && path.startsWith(trials->datasetFolder()))
        trials->setDatasetFolder(trials->datasetFolder()); // re-reads the snapshot files
}

QWidget* MainWindowContext::window() { return &_window; }
void MainWindowContext::addDock(QDockWidget* dock, Qt::DockWidgetArea area) { _window.addWorkflowDock(dock, area); }
QMenu* MainWindowContext::cellMenu() { return _window.cellMenu(); }
QMenu* MainWindowContext::modelMenu() { return _window.modelMenu(); }
QToolBar* MainWindowContext::toolBar() { return _window.mainToolBar(); }
QAction* MainWindowContext::stopAction() { return _window.stopAction(); }

QAction* MainWindowContext::workflowAction(const QString& objectName) { return _window.findChild<QAction*>(objectName); }

void MainWindowContext::showTargetOffset(const std::optional<snapid::cell::PoseOffset>& offset) {
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) {
        viewer->setTargetOffset(offset);
        if (offset) viewer->setPartOffset(*offset);
    }
}

QFuture<std::string> MainWindowContext::trialSnapshotJpeg() { return _window.trialSnapshotJpeg(); }

void MainWindowContext::addUnsavedWork(QObject* owner, WorkflowUnsavedWork work) {
    _window.addUnsavedWork(owner, {std::move(work.what), std::move(work.save)});
}

QRect MainWindowContext::liveViewsGeometry() const {
    QRect live;
    for (const char* name : {"partViewer", "ftPlot"}) {
        const ViewDock* view = _window.dock(QString::fromLatin1(name));
        // A dock behind another's tab shows nothing (its region is empty).
        if (view && view->isVisible() && !view->visibleRegion().isEmpty())
            live |= QRect(view->mapToGlobal(QPoint(0, 0)), view->size());
    }
    return live;
}

bool MainWindowContext::changeLiveViewsHeight(int delta_px) {
    ViewDock* viewer = _window.dock(QStringLiteral("partViewer"));
    ViewDock* below = _window.dock(QStringLiteral("treeEditor")); // the row under the live views
    if (!viewer || !below || !viewer->isVisible() || !below->isVisible() || _window.dockWidgetArea(viewer) != _window.dockWidgetArea(below))
        return false;
    _window.resizeDocks({viewer, below}, {viewer->height() + delta_px, below->height() - delta_px}, Qt::Vertical);
    if (QLayout* layout = _window.layout()) layout->activate(); // the docks' new geometry, now
    return true;
}

} // namespace snapid::studio
