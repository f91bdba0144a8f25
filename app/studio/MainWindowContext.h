// SPDX-License-Identifier: Apache-2.0
// The main window as the workflows' context: its documents, cell session and selection, the
// view actions on its docks (found by objectName), and its menus and dock areas as their host.
// The only place a workflow's request reaches a view's widget.
#pragma once

#include "workflows/WorkflowContext.h"

namespace snapid::studio {

class MainWindow;

class MainWindowContext : public WorkflowContext, public WorkflowViews, public WorkflowHost {
    Q_OBJECT
public:
    /// A child of `window`, following its projectChanged(), datasetChanged(), modelChanged() and
    /// the tree editor's modelEdited().
    explicit MainWindowContext(MainWindow& window);

    snapid::project::Project* project() override;
    const snapid::Model* model() const override;
    CellSession& cellSession() override;
    snapid::widgets::TrialSelection& selection() override;
    bool reloadDataset() override;
    const snapid::Dataset* dataset() const override;
    bool saveProject() override;
    const QSet<QString>& excludedTrials() const override;
    bool reloadModel() override;
    void showDataset(const std::string& name, snapid::Dataset dataset) override;

    void liveTrialStarted() override;
    void showDecision(const snapid::Decision& decision, const snapid::IdentifySettings& settings) override;
    void showCurrentTrial(const snapid::Trial& trial) override;
    void clearDecision() override;
    void showToolPath(const std::vector<snapid::cell::TaskPose>& path) override;
    void showReplayPose(const std::array<double, 6>& jointAngles, const snapid::cell::TaskPose& tcp) override;
    void endReplay() override;
    void setTrialSnapshotSource(std::function<QImage()> source) override;
    void trialImageStored(const QString& path) override;

    QWidget* window() override;
    void addDock(QDockWidget* dock, Qt::DockWidgetArea area) override;
    QMenu* cellMenu() override;
    QMenu* modelMenu() override;
    QToolBar* toolBar() override;
    QAction* stopAction() override;

    QAction* workflowAction(const QString& objectName) override;
    void showTargetOffset(const std::optional<snapid::cell::PoseOffset>& offset) override;
    QFuture<std::string> trialSnapshotJpeg() override;
    void addUnsavedWork(QObject* owner, WorkflowUnsavedWork work) override;
    QRect liveViewsGeometry() const override;
    bool changeLiveViewsHeight(int delta_px) override;

private:
    MainWindow& _window;
};

} // namespace snapid::studio
