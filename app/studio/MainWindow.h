// SPDX-License-Identifier: Apache-2.0
// The Studio's main window: it only wires. It owns the documents (project, dataset, model), the
// shared trial selection, the undo stack and the cell session, and hands them to the views' docks.
#pragma once

#include "CellSession.h"
#include "ExcludedTrials.h"
#include "GuiStallMonitor.h"
#include "project/Project.h"
#include "StudioCommandLine.h"

#include "common/FocusUndoGroup.h"
#include "common/TrialSelection.h"
#include "method/Dataset.h"
#include "method/Model.h"

#include <QFuture>
#include <QList>
#include <QMainWindow>
#include <QPointer>
#include <QTimer>
#include <QUndoStack>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class QAction;
class QComboBox;
class QDockWidget;
class QImage;
class QMenu;
class QMessageBox;

namespace snapid::studio {

using snapid::project::Project;

class MessageLog;
class StudioStatusBar;
class ViewDock;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `log` receives the messages shown in the log dock (nullptr: the window makes its own).
    explicit MainWindow(const StudioOptions& options = {}, MessageLog* log = nullptr, QWidget* parent = nullptr);
    ~MainWindow() override;

    // ---- documents ----
    /// Opens a project folder (and its active dataset and model). Errors go to a dialog (or, when
    /// not interactive, to the log) naming the file and the field; returns false then.
    bool openProject(const QString& folder);
    /// Creates a project in `folder` and opens it.
    bool newProject(const QString& folder, const QString& name);
    void closeProject();
    /// --project, else the last project (QSettings), if any.
    void openStartupProject();
    /// Reads the active dataset again (after a workflow wrote to it).
    bool reloadDataset();
    /// Makes `name` the project's active dataset with `dataset` as its content, already read (a
    /// running campaign's trials so far): the views show it at once, without reading the disk or
    /// the model again. When it continues the dataset shown (the same trials, then new ones) the
    /// views only add the new trials (ViewDock::appendTrials).
    void showDataset(const std::string& name, snapid::Dataset dataset);
    /// Adds one recorded trial to the shown dataset `name` and to the views, without copying the
    /// dataset (what showDataset costs per trial: O(trials)). False, and nothing changes, when
    /// `name` is not the dataset shown or it holds a trial of that id already.
    bool appendTrial(const std::string& name, snapid::Trial trial);

    const Project* project() const { return _project ? &*_project : nullptr; }
    /// For workflows that change the project (active dataset or model): call saveProject() after.
    Project* project() { return _project ? &*_project : nullptr; }
    /// Writes project.json; errors go to the log and a dialog. False on failure.
    bool saveProject();
    /// Reads the project's active model again (after a deploy or rollback) and hands it to the views.
    bool reloadModel();
    const snapid::Dataset* dataset() const { return _dataset.get(); }
    const snapid::Model* model() const { return _model.get(); }

    // ---- what the views and the workflows share ----
    snapid::widgets::TrialSelection& selection() { return _selection; }
    QUndoStack& undoStack() { return _undoStack; }
    ExcludedTrials& excludedTrials() { return _excluded; }
    CellSession& cellSession() { return *_cell; }
    GuiStallMonitor& stallMonitor() { return _stallMonitor; }
    StudioStatusBar* studioStatusBar() const { return _statusBar; }
    MessageLog& messageLog() { return *_log; }
    const QList<ViewDock*>& docks() const { return _docks; }
    /// The dock with this objectName ("trialBrowser", "partViewer", "ftPlot", "scoreScatter",
    /// "treeEditor", "messageLog"), or nullptr.
    ViewDock* dock(const QString& objectName) const;

    // ---- where workflows put their actions and docks (see workflows/Workflows.h) ----
    QMenu* cellMenu() const { return _cellMenu; }
    QMenu* modelMenu() const { return _modelMenu; }
    QMenu* viewMenu() const { return _viewMenu; }
    QToolBar* mainToolBar() const { return _toolBar; }
    /// Adds a workflow's dock (objectName set) to the window and the View menu; call it while
    /// the workflows install (before the saved layout is restored).
    void addWorkflowDock(QDockWidget* dock, Qt::DockWidgetArea area);
    /// The image stored with a trial (trials/<id>.jpg): the camera's frame when a camera workflow
    /// set a source, else the 3-D viewer's render. Null when neither can give one.
    QImage trialSnapshot();
    /// trialSnapshot() as JPEG bytes: the image is taken now, on the GUI thread (the GL frame or the
    /// camera's last frame: the only part that must run there), and encoded on the thread pool.
    /// The result is empty when there is no image.
    QFuture<std::string> trialSnapshotJpeg();
    void setTrialSnapshotSource(std::function<QImage()> source) { _snapshotSource = std::move(source); }

    /// Work a workflow holds that closing must not lose (a collection trial awaiting its outcome):
    /// `what` says what it is now (empty: nothing), `save(reason, done)` writes it and then calls
    /// `done` on the GUI thread. A close asks first, as during a motion; SIGTERM saves without
    /// asking. Dropped when `owner` is destroyed.
    struct UnsavedWork {
        std::function<QString()> what;
        std::function<void(const QString& reason, std::function<void()> done)> save;
    };
    void addUnsavedWork(QObject* owner, UnsavedWork work);

    QAction* stopAction() const { return _stop; }
    QAction* runTrialAction() const { return _runTrial; }

    /// Dialogs for errors (true, the default) or only log messages (screenshots, scripts).
    void setInteractive(bool interactive) { _interactive = interactive; }

    /// Excludes / includes trials through the undo stack.
    void excludeTrials(const QStringList& ids);
    void includeTrials(const QStringList& ids);

    void saveLayout() const;
    void restoreLayout();

public slots:
    /// Stops the cell's arm (always enabled, Esc).
    void stopCell();
    /// Runs one trial on the open cell at a random offset of the paper's grid.
    bool runOneTrial();
    /// Opens the cell: "virtual" or a cell description file (remembered in the recent cells). A UR3
    /// cell connects in the background; false when the file cannot be read or the cell is busy.
    bool openCellDescription(const QString& fileOrVirtual);
    /// The user's acknowledgement of a latched safety stop (the status bar's button, Cell menu).
    bool acknowledgeSafetyStop();
    /// Quits without asking (SIGTERM): a motion under way is stopped and its job ends first.
    void quitWithoutAsking();

signals:
    /// The window's first frame is on screen and the event loop went idle (start-up measurement).
    void firstFrameShown();
    void projectChanged();
    /// The active dataset was read (again): a project opened or a workflow wrote to it.
    void datasetChanged();
    /// The active model was read (again): a project opened, a deploy or a rollback.
    void modelChanged();

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void changeEvent(QEvent* event) override;
    void childEvent(QChildEvent* event) override;

private:
    // The implementation is split by concept: MainWindow.cpp (construction, docks, events),
    // MainWindowMenus.cpp, MainWindowLayout.cpp, MainWindowProject.cpp, MainWindowCell.cpp and
    // MainWindowClose.cpp.
    void createDocks();
    void createActions();
    void createMenus();
    void createToolBar();
    void arrangeDefaultLayout();
    /// Keeps the arranged layout as the one Reset Layout returns to.
    void keepDefaultLayout();
    void applyDefaultSizes();
    void retranslateUi();
    void reportError(const QString& title, const QString& message);
    void loadDocuments();
    void pushDocuments();
    /// True when `dataset` holds the trials shown, in order, and more after them.
    bool continuesShownDataset(const snapid::Dataset& dataset) const;
    void onExcludedChanged(const QSet<QString>& ids);
    void onSnapshotTimer();
    void onTrialFinished(const TrialRunResult& result);
    void fillRecentMenu();
    void fillRecentCellsMenu();
    void chooseCellDescription();
    void updateCellSelector();
    void onCellSelectorActivated(int row);
    /// The cell session's signals to the status bar, the actions and the views.
    void connectCellSession();
    void onCellOpened();
    void chooseNewProject();
    void chooseOpenProject();
    /// Closing during a motion: true when the user chose to stop the arm and quit.
    bool confirmCloseDuringMotion();
    /// Stops the motion under way, then closes once its job has ended (or after a timeout).
    void stopThenClose(const std::string& reason);
    /// The first workflow work a close would lose, or nullptr.
    const UnsavedWork* unsavedWork() const;
    bool confirmCloseWithUnsavedWork(const QString& what);
    void saveThenClose(const UnsavedWork& work, const QString& reason);
    void resetLayout();
    void about();

    StudioOptions _options;
    std::unique_ptr<MessageLog> _ownLog;
    MessageLog* _log = nullptr;
    bool _interactive = true;

    snapid::widgets::TrialSelection _selection;
    QUndoStack _undoStack;
    snapid::widgets::FocusUndoGroup _undoGroup; ///< Edit > Undo: this stack or the focused view's
    ExcludedTrials _excluded;
    CellSession* _cell = nullptr;
    GuiStallMonitor _stallMonitor;
    QTimer _snapshotTimer;
    bool _liveViewsNeedUpdate = false;

    std::optional<Project> _project;
    std::unique_ptr<snapid::Dataset> _dataset;
    std::unique_ptr<snapid::Model> _model;

    QList<ViewDock*> _docks;
    StudioStatusBar* _statusBar = nullptr;
    QByteArray _defaultState;
    bool _firstFrameSeen = false;
    bool _defaultSizesPending = false;
    int _liveTrialCount = 0;

    QMenu* _fileMenu = nullptr;
    QMenu* _recentMenu = nullptr;
    QMenu* _editMenu = nullptr;
    QMenu* _viewMenu = nullptr;
    QMenu* _cellMenu = nullptr;
    QMenu* _modelMenu = nullptr;
    QMenu* _helpMenu = nullptr;
    std::function<QImage()> _snapshotSource;
    QToolBar* _toolBar = nullptr;
    QComboBox* _cellBox = nullptr;
    QAction* _newProject = nullptr;
    QAction* _openProject = nullptr;
    QAction* _quit = nullptr;
    QAction* _undo = nullptr;
    QAction* _redo = nullptr;
    QAction* _runTrial = nullptr;
    QAction* _stop = nullptr;
    QAction* _acknowledge = nullptr;
    QAction* _resetLayout = nullptr;
    QAction* _about = nullptr;
    QAction* _cellVirtual = nullptr;
    QAction* _cellDescription = nullptr;
    QMenu* _recentCellsMenu = nullptr;
    QString _cellFile = QStringLiteral("virtual"); // the open cell: "virtual" or its description file
    bool _closeWhenStopped = false;    // a close waits for the stopped job to end
    bool _closeWhenSaved = false;      // a close waits for a workflow's unsaved work to be written
    std::vector<std::pair<QPointer<QObject>, UnsavedWork>> _unsavedWork;
    bool _quitWithoutAsking = false;   // SIGTERM: close and quit, no question
    QMessageBox* _closeQuestion = nullptr; // open while the user is asked
};

} // namespace snapid::studio
