// SPDX-License-Identifier: Apache-2.0
#include "MainWindowContext.h"

#include "MainWindow.h"
#include "ViewDock.h"

#ifdef SNAPID_HAVE_PARTVIEWER
#include "partviewer/PartViewerWidget.h"
#endif
#ifdef SNAPID_HAVE_TREEEDITOR
#include "treeeditor/TreeEditorWidget.h"
#endif
#ifdef SNAPID_HAVE_SCORESCATTER
#include "scorescatter/ScoreScatterWidget.h"
#endif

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

void MainWindowContext::liveTrialStarted() {
    for (ViewDock* d : _window.docks()) d->liveTrialStarted();
}

void MainWindowContext::showDecision(const snapid::Decision& decision, const snapid::IdentifySettings& settings) {
#ifdef SNAPID_HAVE_TREEEDITOR
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->setDecision(decision, settings);
#else
    (void)decision;
    (void)settings;
#endif
}

void MainWindowContext::showCurrentTrial(const snapid::Trial& trial) {
#ifdef SNAPID_HAVE_SCORESCATTER
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) scatter->setCurrentTrial(trial);
#else
    (void)trial;
#endif
}

void MainWindowContext::clearDecision() {
#ifdef SNAPID_HAVE_TREEEDITOR
    if (auto* tree = viewOf<snapid::widgets::TreeEditorWidget>(_window, "treeEditor")) tree->clearDecision();
#endif
#ifdef SNAPID_HAVE_SCORESCATTER
    if (auto* scatter = viewOf<snapid::widgets::ScoreScatterWidget>(_window, "scoreScatter")) scatter->clearCurrentTrial();
#endif
}

void MainWindowContext::showToolPath(const std::vector<snapid::cell::TaskPose>& path) {
#ifdef SNAPID_HAVE_PARTVIEWER
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) viewer->setRecoveryPath(path);
#else
    (void)path;
#endif
}

void MainWindowContext::showReplayPose(const std::array<double, 6>& jointAngles, const snapid::cell::TaskPose& tcp) {
#ifdef SNAPID_HAVE_PARTVIEWER
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) {
        viewer->setLiveTrialRunning(true);
        viewer->setJointAngles(jointAngles);
        viewer->setPartPose(tcp);
    }
#else
    (void)jointAngles;
    (void)tcp;
#endif
}

void MainWindowContext::endReplay() {
#ifdef SNAPID_HAVE_PARTVIEWER
    if (auto* viewer = viewOf<snapid::widgets::partviewer::PartViewerWidget>(_window, "partViewer")) viewer->setLiveTrialRunning(false);
#endif
}

} // namespace snapid::studio
