// SPDX-License-Identifier: Apache-2.0
// What a workflow needs of the Studio, without the main window: the open project and model, the
// cell session, the shared selection, the few view actions the workflows drive, and where a
// workflow puts its docks and actions. The window implements all three (MainWindowContext); a
// test may implement the documents part with real objects.
#pragma once

#include "project/Project.h"

#include "cell/TaskFrame.h"
#include "method/Dataset.h"
#include "method/Model.h"
#include "method/Identifier.h"

#include <QFuture>
#include <QImage>
#include <QObject>
#include <QRect>
#include <QSet>
#include <QString>

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

class QAction;
class QDockWidget;
class QMenu;
class QToolBar;
class QWidget;

namespace snapid::widgets {
class TrialSelection;
}

namespace snapid::studio {

class CellSession;

/// The documents and the cell a workflow works on.
class WorkflowContext : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    /// The open project, or nullptr. A workflow that changes it saves it through the project.
    virtual snapid::project::Project* project() = 0;
    /// The project's active model as deployed, or nullptr.
    virtual const snapid::Model* model() const = 0;
    virtual CellSession& cellSession() = 0;
    virtual snapid::widgets::TrialSelection& selection() = 0;
    /// Reads the active dataset again after the workflow wrote to it.
    virtual bool reloadDataset() = 0;
    /// The active dataset as the views show it, or nullptr.
    virtual const snapid::Dataset* dataset() const = 0;
    /// Writes project.json after the workflow changed the project; false (reported) on failure.
    virtual bool saveProject() = 0;
    /// The ids of the active dataset's excluded trials (training leaves them out).
    virtual const QSet<QString>& excludedTrials() const = 0;
    /// Reads the project's active model again (after a deploy or a rollback) for every view.
    virtual bool reloadModel() = 0;
    /// Makes `name` the project's active dataset with `dataset` (already read: a running
    /// campaign's trials so far) as its content, without reading the disk or the model again.
    virtual void showDataset(const std::string& name, snapid::Dataset dataset) = 0;

    /// Whether a run of the open project (this session's or an earlier one) seated the part, as
    /// the Run workflow last said (setAnyRunSeated); false before it has read the project's runs.
    bool anyRunSeated() const { return _anyRunSeated; }
    /// The Run workflow's answer; anyRunSeatedChanged() when it differs from the last.
    void setAnyRunSeated(bool seated) {
        if (seated == _anyRunSeated) return;
        _anyRunSeated = seated;
        emit anyRunSeatedChanged(seated);
    }

signals:
    /// Another project was opened (or the project closed).
    void projectChanged();
    /// The active dataset was read (again): a project opened or a workflow wrote to it.
    void datasetChanged();
    /// The active model was read (again): a project opened, a deploy or a rollback.
    void modelChanged();
    /// The user edited the model in the tree editor (not deployed).
    void modelEdited(const snapid::Model& model);
    /// anyRunSeated() changed: a run seated, or another project (with or without one) opened.
    void anyRunSeatedChanged(bool seated);

private:
    bool _anyRunSeated = false;
};

/// Work a workflow holds that closing the window must not lose (a collection trial awaiting its
/// outcome): `what` says what it is now (empty: nothing), `save(reason, done)` writes it and then
/// calls `done` on the GUI thread.
struct WorkflowUnsavedWork {
    std::function<QString()> what;
    std::function<void(const QString& reason, std::function<void()> done)> save;
};

/// What the workflows show in the other views.
class WorkflowViews {
public:
    virtual ~WorkflowViews() = default;

    /// A live trial starts on the cell: every view resets its live display.
    virtual void liveTrialStarted() = 0;
    /// The tree editor shows a decision's paths; clearDecision() removes them.
    virtual void showDecision(const snapid::Decision& decision, const snapid::IdentifySettings& settings) = 0;
    /// The score scatter marks a trial that is not in the dataset (a run's insertion).
    virtual void showCurrentTrial(const snapid::Trial& trial) = 0;
    /// Both of the above removed.
    virtual void clearDecision() = 0;
    /// The 3-D viewer draws a tool path in the task frame (empty: none).
    virtual void showToolPath(const std::vector<snapid::cell::TaskPose>& path) = 0;
    /// The 3-D viewer shows the arm and part at a pose that is not the cell's (a replay);
    /// endReplay() gives the view back to the cell.
    virtual void showReplayPose(const std::array<double, 6>& jointAngles, const snapid::cell::TaskPose& tcp) = 0;
    virtual void endReplay() = 0;
    /// The image stored with each new trial comes from `source` (empty: the 3-D viewer's render).
    virtual void setTrialSnapshotSource(std::function<QImage()> source) = 0;
    /// An image was stored at `path`: the trial browser reads its images again when `path` is in
    /// the dataset it shows.
    virtual void trialImageStored(const QString& path) = 0;
    /// An action another workflow installed, by objectName ("retrainDeployAction"), or nullptr.
    virtual QAction* workflowAction(const QString& objectName) = 0;
    /// The 3-D viewer marks the next trial's target offset and places the part there (nullopt: no mark).
    virtual void showTargetOffset(const std::optional<snapid::cell::PoseOffset>& offset) = 0;
    /// The image stored with a trial (the camera's frame or the 3-D view), taken now and encoded
    /// as JPEG on the thread pool; empty when there is none.
    virtual QFuture<std::string> trialSnapshotJpeg() = 0;
    /// A close asks before it loses `work` (and SIGTERM saves it); dropped with `owner`.
    virtual void addUnsavedWork(QObject* owner, WorkflowUnsavedWork work) = 0;
    /// Where the live views (the 3-D viewer and the F/T plot) are on the screen, in global
    /// coordinates; empty when neither is shown. A workflow's window opens beside them.
    virtual QRect liveViewsGeometry() const = 0;
    /// Makes the live views' row `delta_px` taller (negative: shorter), the views below it giving or
    /// taking the height; false when the window's layout has no such row.
    virtual bool changeLiveViewsHeight(int delta_px) = 0;
};

/// A workflow dock's property naming the view (its object name, "treeEditor") that the default
/// layout tabs the dock with; without it, a view of the dock's area.
inline constexpr char kTabbedWithProperty[] = "snapidTabbedWith";

/// Where a workflow puts its docks and actions: the window, without its type.
class WorkflowHost {
public:
    virtual ~WorkflowHost() = default;

    /// The window: the parent of the workflows' docks, actions and dialogs.
    virtual QWidget* window() = 0;
    /// Adds a dock (objectName set) to the window and its View menu; only while the workflows
    /// install (before the saved layout is restored).
    virtual void addDock(QDockWidget* dock, Qt::DockWidgetArea area) = 0;
    virtual QMenu* cellMenu() = 0;
    virtual QMenu* modelMenu() = 0;
    virtual QToolBar* toolBar() = 0;
    /// The window's Stop action (the collection's Run page stops its campaign on it too).
    virtual QAction* stopAction() = 0;
};

} // namespace snapid::studio
