// SPDX-License-Identifier: Apache-2.0
#include "MainWindowContext.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include "partviewer/PartViewerWidget.h"
#include "treeeditor/TreeEditorWidget.h"
#include "scorescatter/ScoreScatterWidget.h"

#include <QAction>

#include <utility>

namespace snapid::studio {

namespace {

template <class W>
[[maybe_unused]] W* viewOf(MainWindow& window, const char* dockName) {
    ViewDock* dock = window.dock(QString::fromLatin1(dockName));
    return dock ? dock->findChild<W*>() : nullptr;
}

} // namespace

MainWindowContext::MainWindowContext(MainWindow& window) : WorkflowContext(&window), _window(window) {
    connect(&_window, &MainWindow::projectChanged, this, &WorkflowContext::projectChanged);
}

snapid::project::Project* MainWindowContext::project() { return _window.project(); }
const snapid::Model* MainWindowContext::model() const { return _window.model(); }
CellSession& MainWindowContext::cellSession() { return _window.cellSession(); }
snapid::widgets::TrialSelection& MainWindowContext::selection() { return _window.selection(); }
bool MainWindowContext::reloadDataset() { return _window.reloadDataset(); }
const snapid::Dataset* MainWindowContext::dataset() const { return _window.dataset(); }
bool MainWindowContext::saveProject() { return _window.saveProject(); }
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

QWidget* MainWindowContext::dialogParent() { return &_window; }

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

} // namespace snapid::studio
