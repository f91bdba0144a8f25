// SPDX-License-Identifier: Apache-2.0
#include "MainWindow.h"

#include "DockTitleAction.h"
#include "LanguageMenu.h"
#include "LanguageSetting.h"
#include "MessageLog.h"
#include "RecentProjects.h"
#include "SafetyStopBar.h"
#include "ScreenFit.h"
#include "WheelFocusGuard.h"
#include "StudioStatusBar.h"
#include "ViewDocks.h"
#include "workflows/Workflows.h"

#include "cell/OffsetPlan.h"
#include "method/ModelFormat.h"
#include "method/BuildInfo.h"

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QLoggingCategory>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRandomGenerator>
#include <QScreen>
#include <QSignalBlocker>
#include <QSettings>
#include <QToolBar>
#include <QToolButton>
#include <QWindow>
#include <QtConcurrent/QtConcurrentRun>

namespace snapid::studio {

Q_LOGGING_CATEGORY(lcWindow, "snapid.studio")

namespace {
constexpr int kLayoutVersion = 1;
constexpr int kSnapshotPeriod_ms = 33; // ~30 Hz: the live views' update rate
// How long a close waits for the stopped job to end (a stop takes a controller cycle or two, the
// back-off of an abort a second) before the window closes anyway.
constexpr int kStopBeforeClose_ms = 10000;

/// The close question (objectName `name`), open in `*question` while asked (a SIGTERM answers it);
/// true on Yes.
bool askBeforeClose(QWidget* parent, QMessageBox** question, const QString& name, const QString& title,
                    const QString& text, const QString& details, const QString& yes) {
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Yes | QMessageBox::Cancel, parent);
    box.setObjectName(name);
    box.setInformativeText(details);
    box.button(QMessageBox::Yes)->setText(yes);
    box.setDefaultButton(QMessageBox::Cancel);
    box.setEscapeButton(QMessageBox::Cancel);
    *question = &box;
    const int answer = box.exec();
    *question = nullptr;
    return answer == QMessageBox::Yes;
}

const char* kGeometryKey = "window/geometry";
const char* kStateKey = "window/state";

const char* kRecentCellsKey = "cells/recent";
constexpr int kMaxRecentCells = 8;
// The cell selector's fixed rows; the recent cell descriptions follow them.
constexpr int kVirtualRow = 0;
constexpr int kDescriptionRow = 1;

QStringList recentCells() { return QSettings().value(kRecentCellsKey).toStringList(); }

void addRecentCell(const QString& file) {
    QStringList files = recentCells();
    files.removeAll(file);
    files.prepend(file);
    while (files.size() > kMaxRecentCells) files.removeLast();
    QSettings().setValue(kRecentCellsKey, files);
}
} // namespace

MainWindow::MainWindow(const StudioOptions& options, MessageLog* log, QWidget* parent)
    : QMainWindow(parent), _options(options) {
    if (!log) {
        _ownLog = std::make_unique<MessageLog>();
        log = _ownLog.get();
    }
    _log = log;
    setObjectName(QStringLiteral("studioMainWindow"));
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);

    _cell = new CellSession(this);
    connect(_cell, &CellSession::trialFinished, this, &MainWindow::onTrialFinished);
    connect(_cell, &CellSession::cellOpened, this, &MainWindow::onCellOpened);
    connect(_cell, &CellSession::cellFailed, this, [this](const QString& error) {
        reportError(tr("Cannot connect the cell"), error);
        _statusBar->showMessage(error);
        _statusBar->showCell(*_cell);
        updateCellSelector();
    });
    connect(_cell, &CellSession::connectingChanged, this, [this](bool connecting) {
        _runTrial->setEnabled(!connecting && !_cell->isBusy());
        if (connecting)
            _statusBar->showMessage(tr("Connecting to the cell '%1'…").arg(QString::fromStdString(_cell->description().name)));
        _statusBar->showCell(*_cell);
    });
    connect(&_excluded, &ExcludedTrials::changed, this, &MainWindow::onExcludedChanged);

    _statusBar = new StudioStatusBar(this);
    setStatusBar(_statusBar);
    _statusBar->setSafetyLimits(_cell->safetyLimits());
    _statusBar->showCell(*_cell);

    createActions();
    createDocks();
    createMenus();
    createToolBar();
    installWorkflows(*this);
    arrangeDefaultLayout();
    _defaultState = saveState(kLayoutVersion);
    retranslateUi();
    restoreLayout();
    new ScreenFitGuard(*this); // docks and restored geometries never take the window off its screen
    qApp->installEventFilter(new WheelFocusGuard(this)); // scrolling a dock changes no spin box

    _snapshotTimer.setInterval(kSnapshotPeriod_ms);
    connect(&_snapshotTimer, &QTimer::timeout, this, &MainWindow::onSnapshotTimer);
    _snapshotTimer.start();
    // Measured from the first frame on: building the window is start-up, not a blocked GUI.
    connect(this, &MainWindow::firstFrameShown, &_stallMonitor, &GuiStallMonitor::start);

    qCInfo(lcWindow, "SnapID Studio %s started", SNAPID_VERSION);
    if (_options.cell != QLatin1String("virtual")) openCellDescription(_options.cell);
    else qCInfo(lcWindow, "Cell: the virtual cell");
}

MainWindow::~MainWindow() {
    _snapshotTimer.stop();
    _stallMonitor.stop();
    _cell->stop();
    // The docks reference the documents: delete them before the documents go.
    qDeleteAll(_docks);
    _docks.clear();
}

// ---------------------------------------------------------------------------------------------
// construction

void MainWindow::createActions() {
    _newProject = new QAction(this);
    _newProject->setObjectName(QStringLiteral("newProjectAction"));
    _newProject->setShortcut(QKeySequence::New);
    connect(_newProject, &QAction::triggered, this, &MainWindow::chooseNewProject);
    _openProject = new QAction(this);
    _openProject->setObjectName(QStringLiteral("openProjectAction"));
    _openProject->setShortcut(QKeySequence::Open);
    connect(_openProject, &QAction::triggered, this, &MainWindow::chooseOpenProject);
    _quit = new QAction(this);
    _quit->setShortcut(QKeySequence::Quit);
    _quit->setMenuRole(QAction::QuitRole);
    connect(_quit, &QAction::triggered, this, &QWidget::close);

    _undoGroup.setDefaultStack(&_undoStack);
    _undo = _undoGroup.createUndoAction(this);
    _undo->setShortcut(QKeySequence::Undo);
    _redo = _undoGroup.createRedoAction(this);
    _redo->setShortcut(QKeySequence::Redo);

    _runTrial = new QAction(this);
    _runTrial->setObjectName(QStringLiteral("runTrialAction"));
    _runTrial->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    connect(_runTrial, &QAction::triggered, this, &MainWindow::runOneTrial);
    connect(_cell, &CellSession::busyChanged, _runTrial, [this](bool busy) { _runTrial->setEnabled(!busy); });

    // Stop wins over everything: never disabled, bound to Esc wherever the focus is.
    _stop = new QAction(this);
    _stop->setObjectName(QStringLiteral("stopAction"));
    _stop->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::CTRL | Qt::Key_Period)});
    _stop->setShortcutContext(Qt::ApplicationShortcut);
    connect(_stop, &QAction::triggered, this, &MainWindow::stopCell);
    addAction(_stop);

    _acknowledge = new QAction(this);
    _acknowledge->setObjectName(QStringLiteral("acknowledgeSafetyStopAction"));
    connect(_acknowledge, &QAction::triggered, this, &MainWindow::acknowledgeSafetyStop);
    connect(_statusBar->safetyStopBar(), &SafetyStopBar::acknowledgeRequested, this, &MainWindow::acknowledgeSafetyStop);

    _cellVirtual = new QAction(this);
    _cellVirtual->setObjectName(QStringLiteral("virtualCellAction"));
    connect(_cellVirtual, &QAction::triggered, this, [this] { openCellDescription(QStringLiteral("virtual")); });
    _cellDescription = new QAction(this);
    _cellDescription->setObjectName(QStringLiteral("cellDescriptionAction"));
    _cellDescription->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    connect(_cellDescription, &QAction::triggered, this, &MainWindow::chooseCellDescription);

    _resetLayout = new QAction(this);
    _resetLayout->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0));
    connect(_resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    _about = new QAction(this);
    _about->setShortcut(QKeySequence::HelpContents);
    _about->setMenuRole(QAction::AboutRole);
    connect(_about, &QAction::triggered, this, &MainWindow::about);
}

void MainWindow::createDocks() {
    ViewContext context;
    context.selection = &_selection;
    context.undoStack = &_undoStack;
    context.undoGroup = &_undoGroup;
    context.urdfPath = _options.urdfFile;
    _docks = {createTrialBrowserDock(context, this), createPartViewerDock(context, this),
              createFtPlotDock(context, this),       createScoreScatterDock(context, this),
              createTreeEditorDock(context, this),   createMessageLogDock(*_log, this)};
    for (ViewDock* dock : _docks) {
        connect(dock, &ViewDock::excludeRequested, this, &MainWindow::excludeTrials);
        connect(dock, &ViewDock::includeRequested, this, &MainWindow::includeTrials);
        connect(dock, &ViewDock::nodeSelected, this, [this](snapid::Phase phase, int node) {
            for (ViewDock* d : _docks) d->setNode(phase, node);
        });
    }
}

void MainWindow::createMenus() {
    _fileMenu = menuBar()->addMenu(QString());
    _fileMenu->addAction(_newProject);
    _fileMenu->addAction(_openProject);
    _recentMenu = _fileMenu->addMenu(QString());
    connect(_recentMenu, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
    _fileMenu->addSeparator();
    _fileMenu->addAction(_quit);

    _editMenu = menuBar()->addMenu(QString());
    _editMenu->addAction(_undo);
    _editMenu->addAction(_redo);

    _viewMenu = menuBar()->addMenu(QString());
    int key = Qt::Key_1;
    for (ViewDock* dock : _docks) {
        keepTitleAmpersands(*dock);
        QAction* toggle = dock->toggleViewAction();
        toggle->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(key++)));
        _viewMenu->addAction(toggle);
    }
    _viewMenu->addSeparator();
    _viewMenu->addAction(_resetLayout);
    _viewMenu->addMenu(new LanguageMenu(_options.language.isEmpty() ? storedLanguage() : _options.language, this));

    _cellMenu = menuBar()->addMenu(QString());
    _cellMenu->setToolTipsVisible(true);
    _cellMenu->addAction(_cellVirtual);
    _cellMenu->addAction(_cellDescription);
    _recentCellsMenu = _cellMenu->addMenu(QString());
    connect(_recentCellsMenu, &QMenu::aboutToShow, this, &MainWindow::fillRecentCellsMenu);
    _cellMenu->addSeparator();
    _cellMenu->addAction(_runTrial);
    _cellMenu->addAction(_stop);
    _cellMenu->addAction(_acknowledge);

    _modelMenu = menuBar()->addMenu(QString());
    _modelMenu->setObjectName(QStringLiteral("modelMenu"));

    _helpMenu = menuBar()->addMenu(QString());
    _helpMenu->addAction(_about);
}

void MainWindow::createToolBar() {
    _toolBar = addToolBar(QString());
    _toolBar->setObjectName(QStringLiteral("mainToolBar"));
    _toolBar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    _toolBar->addAction(_stop);
    if (auto* stopButton = qobject_cast<QToolButton*>(_toolBar->widgetForAction(_stop))) {
        stopButton->setObjectName(QStringLiteral("stopButton"));
        // Red and bold so it is found without looking; sizes follow the font (high-DPI clean).
        stopButton->setStyleSheet(QStringLiteral(
            "QToolButton { background: #d01919; color: white; font-weight: bold; padding: 0.25em 1.2em;"
            " border: 1px solid #8a0e0e; border-radius: 3px; }"
            "QToolButton:pressed { background: #9a1010; }"));
    }
    _toolBar->addSeparator();
    _toolBar->addAction(_runTrial);
    _toolBar->addSeparator();
    _cellBox = new QComboBox(_toolBar);
    _cellBox->setObjectName(QStringLiteral("cellSelector"));
    _toolBar->addWidget(_cellBox);
    updateCellSelector();
    connect(_cellBox, &QComboBox::activated, this, [this](int row) {
        if (row == kVirtualRow) openCellDescription(QStringLiteral("virtual"));
        else if (row == kDescriptionRow) chooseCellDescription();
        else openCellDescription(_cellBox->itemData(row).toString());
        updateCellSelector(); // back to the open cell until the new one connects
    });
}

void MainWindow::arrangeDefaultLayout() {
    ViewDock* browser = dock(QStringLiteral("trialBrowser"));
    ViewDock* viewer = dock(QStringLiteral("partViewer"));
    ViewDock* plot = dock(QStringLiteral("ftPlot"));
    ViewDock* scatter = dock(QStringLiteral("scoreScatter"));
    ViewDock* tree = dock(QStringLiteral("treeEditor"));
    ViewDock* log = dock(QStringLiteral("messageLog"));
    for (ViewDock* d : _docks) {
        d->setFloating(false);
        d->show();
    }
    addDockWidget(Qt::LeftDockWidgetArea, browser);
    addDockWidget(Qt::RightDockWidgetArea, viewer);
    splitDockWidget(viewer, plot, Qt::Horizontal);
    splitDockWidget(viewer, tree, Qt::Vertical);
    splitDockWidget(plot, scatter, Qt::Vertical);
    addDockWidget(Qt::BottomDockWidgetArea, log);
    // The workflows' docks open as tabs beside a view, never as another row: a row of its own would
    // need more height than the screen has once several are open.
    for (QDockWidget* workflowDock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
        if (_docks.contains(static_cast<ViewDock*>(workflowDock))) continue;
        workflowDock->setFloating(false);
        const Qt::DockWidgetArea area = dockWidgetArea(workflowDock);
        tabifyDockWidget(area == Qt::BottomDockWidgetArea ? log : area == Qt::LeftDockWidgetArea ? browser : scatter,
                         workflowDock);
    }
    _defaultSizesPending = true;
}

void MainWindow::applyDefaultSizes() {
    // Shares of the window's size (it follows the font and the screen), applied once it has one.
    const int w = width(), h = height();
    const int line = fontMetrics().height();
    resizeDocks({dock(QStringLiteral("trialBrowser")), dock(QStringLiteral("partViewer")), dock(QStringLiteral("ftPlot"))},
                {w * 24 / 100, w * 42 / 100, w * 34 / 100}, Qt::Horizontal);
    resizeDocks({dock(QStringLiteral("partViewer")), dock(QStringLiteral("treeEditor"))}, {h * 45 / 100, h * 35 / 100},
                Qt::Vertical);
    resizeDocks({dock(QStringLiteral("ftPlot")), dock(QStringLiteral("scoreScatter"))}, {h * 40 / 100, h * 40 / 100},
                Qt::Vertical);
    resizeDocks({dock(QStringLiteral("messageLog"))}, {line * 6}, Qt::Vertical);
    _defaultSizesPending = false;
}

void MainWindow::retranslateUi() {
    setWindowTitle(_project ? tr("SnapID Studio — %1").arg(QString::fromStdString(_project->name()))
                            : tr("SnapID Studio"));
    _fileMenu->setTitle(tr("&File"));
    _recentMenu->setTitle(tr("Open &Recent"));
    _editMenu->setTitle(tr("&Edit"));
    _viewMenu->setTitle(tr("&View"));
    _cellMenu->setTitle(tr("&Cell"));
    _modelMenu->setTitle(tr("&Model"));
    _helpMenu->setTitle(tr("&Help"));
    _toolBar->setWindowTitle(tr("Main toolbar"));
    _newProject->setText(tr("&New Project…"));
    _openProject->setText(tr("&Open Project…"));
    _quit->setText(tr("&Quit"));
    _undo->setText(tr("&Undo"));
    _redo->setText(tr("&Redo"));
    _runTrial->setText(tr("&Run One Trial"));
    _runTrial->setToolTip(tr("Runs one insertion on the virtual cell at a random offset of the paper's grid (%1)")
                              .arg(_runTrial->shortcut().toString(QKeySequence::NativeText)));
    _stop->setText(tr("&Stop"));
    _stop->setToolTip(tr("Stops the robot now (Esc)"));
    _acknowledge->setText(tr("&Acknowledge Safety Stop"));
    _acknowledge->setToolTip(tr("Clears a latched safety stop so that the arm may move again"));
    _cellVirtual->setText(tr("&Virtual Cell"));
    _cellVirtual->setToolTip(tr("The simulated UR3 and FT300 (always available)"));
    _cellDescription->setText(tr("Cell &Description…"));
    _cellDescription->setToolTip(tr("Opens a cell description: a UR3 with its FT300, real or emulated "
                                    "(resources/cells/emulated.json for `snapid emulate ur3`)"));
    _recentCellsMenu->setTitle(tr("Recent C&ells"));
    _resetLayout->setText(tr("Reset &Layout"));
    _about->setText(tr("&About SnapID Studio"));
    _cellBox->setToolTip(tr("The cell the Studio drives"));
    updateCellSelector();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QMainWindow::changeEvent(event);
}

ViewDock* MainWindow::dock(const QString& objectName) const {
    for (ViewDock* d : _docks)
        if (d->objectName() == objectName) return d;
    return nullptr;
}

// ---------------------------------------------------------------------------------------------
// layout

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState(kLayoutVersion));
}

void MainWindow::restoreLayout() {
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        // A first start: a size from the font, at most nine tenths of the screen.
        const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
        QSize size(em * 150, fontMetrics().height() * 56);
        if (const QScreen* screen = this->screen()) size = size.boundedTo(screen->availableSize() * 0.9);
        resize(size);
    }
    const QByteArray state = settings.value(kStateKey).toByteArray();
    if (!state.isEmpty() && restoreState(state, kLayoutVersion)) _defaultSizesPending = false;
}

void MainWindow::resetLayout() {
    arrangeDefaultLayout();
    restoreState(_defaultState, kLayoutVersion);
    applyDefaultSizes();
    for (ViewDock* dock : findChildren<ViewDock*>()) dock->resetViewLayout();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (_cell->isBusy() && !_closeWhenStopped) {
        // A motion (or a job between motions) is under way: ask, then stop it and let its job end,
        // so the run log and the campaign record what was done before the window goes.
        event->ignore();
        // (A SIGTERM may also come while the question is open: it answers it.)
        if (_quitWithoutAsking || confirmCloseDuringMotion())
            stopThenClose(_quitWithoutAsking ? "the Studio got SIGTERM during a motion" : "the Studio was closed during a motion");
        return;
    }
    if (const UnsavedWork* work = _closeWhenSaved ? nullptr : unsavedWork()) {
        event->ignore();
        const QString what = work->what();
        if (_quitWithoutAsking || confirmCloseWithUnsavedWork(what))
            saveThenClose(*work, _quitWithoutAsking ? tr("the Studio got SIGTERM before the confirmation")
                                                    : tr("confirmed when the Studio was closed"));
        return;
    }
    saveLayout();
    _cell->stop();
    QMainWindow::closeEvent(event);
    if (event->isAccepted() && _quitWithoutAsking) QTimer::singleShot(0, qApp, &QCoreApplication::quit);
}

bool MainWindow::confirmCloseDuringMotion() {
    if (!_interactive) return true;
    return askBeforeClose(this, &_closeQuestion, QStringLiteral("closeDuringMotionQuestion"), tr("Quit during a motion"),
                          tr("The arm of %1 is moving. Stop it and quit?").arg(_cell->robotName()),
                          tr("The arm stops now; the run log records the run as stopped with what was done, and the "
                             "collection keeps every trial already recorded (the campaign resumes later)."),
                          tr("Stop the Arm and Quit")) ||
           _quitWithoutAsking;
}

void MainWindow::stopThenClose(const std::string& reason) {
    if (_closeWhenStopped) return;
    _closeWhenStopped = true;
    qCWarning(lcWindow, "Closing: %s; the arm is stopped first", reason.c_str());
    _cell->stopFor(reason);
    auto closeOnce = [this] { QTimer::singleShot(0, this, &QWidget::close); };
    connect(_cell, &CellSession::busyChanged, this, [closeOnce](bool busy) { if (!busy) closeOnce(); }, Qt::SingleShotConnection);
    if (!_cell->isBusy()) closeOnce();
    // A job that does not end (a driver that hangs) does not keep the window open for ever.
    QTimer::singleShot(kStopBeforeClose_ms, this, &QWidget::close);
}

void MainWindow::addUnsavedWork(QObject* owner, UnsavedWork work) {
    std::erase_if(_unsavedWork, [](const auto& w) { return w.first.isNull(); });
    _unsavedWork.emplace_back(owner, std::move(work));
}

const MainWindow::UnsavedWork* MainWindow::unsavedWork() const {
    for (const auto& [owner, work] : _unsavedWork)
        if (owner && !work.what().isEmpty()) return &work;
    return nullptr;
}

bool MainWindow::confirmCloseWithUnsavedWork(const QString& what) {
    if (!_interactive) return true;
    return askBeforeClose(this, &_closeQuestion, QStringLiteral("closeWithUnsavedWorkQuestion"), tr("Quit with a trial to confirm"),
                          tr("%1. Record it and quit?").arg(what),
                          tr("The trial is written to the dataset with the outcome selected in the collection wizard, "
                             "its note saying it was confirmed on closing; the campaign resumes with the next trial."),
                          tr("Record the Trial and Quit")) ||
           _quitWithoutAsking;
}

void MainWindow::saveThenClose(const UnsavedWork& work, const QString& reason) {
    if (_closeWhenSaved) return;
    _closeWhenSaved = true;
    qCWarning(lcWindow).noquote() << "Closing:" << work.what() << "- written first (" + reason + ")";
    work.save(reason, [this] { QTimer::singleShot(0, this, &QWidget::close); });
    // A write that does not end does not keep the window open for ever.
    QTimer::singleShot(kStopBeforeClose_ms, this, &QWidget::close);
}

void MainWindow::quitWithoutAsking() {
    _quitWithoutAsking = true;
    if (_closeQuestion) _closeQuestion->reject(); // the question's answer no longer matters
    else close();
}

bool MainWindow::acknowledgeSafetyStop() {
    const auto stop = _cell->safetyStop();
    if (!stop) return false;
    if (!_cell->acknowledgeSafetyStop()) {
        _statusBar->showMessage(tr("The stopped job is still ending: acknowledge once the arm is at rest"), 5000);
        return false;
    }
    qCInfo(lcWindow, "Safety stop acknowledged by the user: %s", stop->reason.c_str());
    _statusBar->showCell(*_cell);
    return true;
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (_defaultSizesPending) applyDefaultSizes();
    if (!_firstFrameSeen && windowHandle()) windowHandle()->installEventFilter(this);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (!_firstFrameSeen && watched == windowHandle() && event->type() == QEvent::Expose && windowHandle()->isExposed()) {
        _firstFrameSeen = true;
        windowHandle()->removeEventFilter(this);
        // Queued behind the first paint: fires once the event loop is idle with the frame shown.
        QTimer::singleShot(0, this, [this] { emit firstFrameShown(); });
    }
    return QMainWindow::eventFilter(watched, event);
}

// ---------------------------------------------------------------------------------------------
// documents

void MainWindow::reportError(const QString& title, const QString& message) {
    qCWarning(lcWindow, "%s: %s", qPrintable(title), qPrintable(message));
    if (_interactive) QMessageBox::critical(this, title, message);
}

bool MainWindow::openProject(const QString& folder) {
    std::optional<Project> project;
    try {
        project = Project::open(QDir(folder).absolutePath().toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot open the project"), QString::fromStdString(e.what()));
        return false;
    }
    closeProject();
    _project = std::move(project);
    RecentProjects::add(QString::fromStdString(_project->folder().string()));
    if (!_project->isVirtualCell()) {
        // The project's cell, relative to its folder, unless --cell named one.
        const QString cell = QDir(QString::fromStdString(_project->folder().string()))
                                 .absoluteFilePath(QString::fromStdString(_project->cell()));
        if (_options.cell == QLatin1String("virtual")) openCellDescription(cell);
    }
    qCInfo(lcWindow, "Opened project '%s' (%s)", _project->name().c_str(), _project->folder().string().c_str());
    loadDocuments();
    retranslateUi();
    emit projectChanged();
    return true;
}

bool MainWindow::newProject(const QString& folder, const QString& name) {
    // A new folder is made; an existing one must be empty (a project there is named by its file).
    const QDir dir(folder);
    if (dir.exists() && !dir.exists(QString::fromLatin1(Project::kFileName)) &&
        !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden)) {
        reportError(tr("Cannot create the project"),
                    tr("The folder %1 is not empty. Choose an empty folder, or type the name of a new one.")
                        .arg(QDir::toNativeSeparators(dir.absolutePath())));
        return false;
    }
    try {
        Project::create(QDir(folder).absolutePath().toStdString(), name.toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot create the project"), QString::fromStdString(e.what()));
        return false;
    }
    return openProject(folder);
}

void MainWindow::closeProject() {
    _selection.clear();
    _undoStack.clear();
    _project.reset();
    _excluded.setIds({});
    pushDocuments(); // the views drop their copies before the documents go
    _dataset.reset();
    _model.reset();
    pushDocuments();
    _statusBar->setModelVersion({});
    retranslateUi();
}

void MainWindow::openStartupProject() {
    if (!_options.projectFolder.isEmpty()) {
        openProject(_options.projectFolder);
        return;
    }
    const QString last = RecentProjects::last();
    if (!last.isEmpty() && QFileInfo(QDir(last).filePath(QString::fromLatin1(Project::kFileName))).exists())
        openProject(last);
}

bool MainWindow::reloadDataset() {
    if (!_project) return false;
    loadDocuments();
    return _dataset != nullptr;
}

void MainWindow::showDataset(const std::string& name, snapid::Dataset dataset) {
    if (!_project) return;
    const bool another = _project->activeDataset() != name || !_dataset;
    if (_project->activeDataset() != name) {
        _project->setActiveDataset(name);
        saveProject();
    }
    // The views take the new dataset before the old one goes (some keep a pointer until then).
    const std::unique_ptr<snapid::Dataset> previous = std::exchange(_dataset, std::make_unique<snapid::Dataset>(std::move(dataset)));
    pushDocuments();
    if (another) { // another dataset: its own excluded trials, and no undo of the last one's edits
        QSet<QString> excluded;
        for (const std::string& id : _project->excludedTrials(name)) excluded.insert(QString::fromStdString(id));
        {
            const QSignalBlocker block(&_excluded);
            _excluded.setIds(excluded);
        }
        _undoStack.clear();
        for (ViewDock* d : _docks) d->setExcludedTrials(excluded);
    }
    emit datasetChanged();
}

void MainWindow::loadDocuments() {
    _dataset.reset();
    _model.reset();
    if (!_project->activeDataset().empty()) {
        try {
            _dataset = std::make_unique<snapid::Dataset>(_project->loadActiveDataset());
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the dataset"), QString::fromStdString(e.what()));
        }
    }
    if (!_project->activeModel().empty()) {
        try {
            _model = std::make_unique<snapid::Model>(snapid::loadModel(_project->modelFile(_project->activeModel())));
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the model"), QString::fromStdString(e.what()));
        }
    }
    QSet<QString> excluded;
    if (_dataset)
        for (const std::string& id : _project->excludedTrials(_project->activeDataset()))
            excluded.insert(QString::fromStdString(id));
    {
        const QSignalBlocker block(&_excluded); // loading is not an edit: nothing to save
        _excluded.setIds(excluded);
    }
    _undoStack.clear();
    pushDocuments();
    for (ViewDock* d : _docks) d->setExcludedTrials(excluded);
    _statusBar->setModelVersion(_model ? QString::fromStdString(_project->activeModel()) : QString());
    if (_dataset)
        qCInfo(lcWindow, "Dataset '%s': %zu trials", _project->activeDataset().c_str(), _dataset->trials.size());
    emit datasetChanged();
    emit modelChanged();
}

bool MainWindow::saveProject() {
    if (!_project) return false;
    try {
        _project->save();
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot save the project"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::reloadModel() {
    if (!_project) return false;
    std::unique_ptr<snapid::Model> model;
    if (!_project->activeModel().empty()) {
        try {
            model = std::make_unique<snapid::Model>(snapid::loadModel(_project->modelFile(_project->activeModel())));
        } catch (const std::exception& e) {
            reportError(tr("Cannot read the model"), QString::fromStdString(e.what()));
            return false;
        }
    }
    _model = std::move(model);
    pushDocuments();
    _statusBar->setModelVersion(_model ? QString::fromStdString(_project->activeModel()) : QString());
    emit modelChanged();
    return true;
}

void MainWindow::addWorkflowDock(QDockWidget* dock, Qt::DockWidgetArea area) {
    makeDockScrollable(*dock); // a tall panel scrolls rather than growing the window
    keepTitleAmpersands(*dock);
    addDockWidget(area, dock);
    if (_viewMenu) _viewMenu->insertAction(_viewMenu->actions().value(_docks.size()), dock->toggleViewAction());
}

QImage MainWindow::trialSnapshot() {
    if (_snapshotSource) {
        QImage image = _snapshotSource();
        if (!image.isNull()) return image;
    }
    if (ViewDock* viewer = dock(QStringLiteral("partViewer"))) return viewer->renderImage();
    return {};
}

QFuture<std::string> MainWindow::trialSnapshotJpeg() {
    return QtConcurrent::run([image = trialSnapshot()]() -> std::string {
        if (image.isNull()) return {};
        QByteArray bytes;
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        if (!image.save(&buffer, "JPG", 90)) return {};
        return bytes.toStdString();
    });
}

void MainWindow::pushDocuments() {
    for (ViewDock* d : _docks) d->setDocuments(_dataset.get(), _model.get());
}

void MainWindow::excludeTrials(const QStringList& ids) {
    if (!ids.isEmpty()) _undoStack.push(new SetTrialsExcludedCommand(_excluded, ids, true));
}

void MainWindow::includeTrials(const QStringList& ids) {
    if (!ids.isEmpty()) _undoStack.push(new SetTrialsExcludedCommand(_excluded, ids, false));
}

void MainWindow::onExcludedChanged(const QSet<QString>& ids) {
    for (ViewDock* d : _docks) d->setExcludedTrials(ids);
    if (!_project || _project->activeDataset().empty()) return;
    std::set<std::string> set;
    for (const QString& id : ids) set.insert(id.toStdString());
    _project->setExcludedTrials(_project->activeDataset(), set);
    try {
        _project->save();
    } catch (const std::exception& e) {
        reportError(tr("Cannot save the project"), QString::fromStdString(e.what()));
    }
}

void MainWindow::fillRecentMenu() {
    _recentMenu->clear();
    const QStringList recent = RecentProjects::list();
    for (const QString& folder : recent)
        _recentMenu->addAction(QDir::toNativeSeparators(folder), this, [this, folder] { openProject(folder); });
    if (recent.isEmpty()) _recentMenu->addAction(tr("No recent projects"))->setEnabled(false);
}

void MainWindow::chooseNewProject() {
    // A save dialog: a folder that does not exist yet may be typed (it is created).
    const QString folder = QFileDialog::getSaveFileName(this, tr("New project: an empty or a new folder"), QString(),
                                                        QString(), nullptr, QFileDialog::ShowDirsOnly);
    if (folder.isEmpty()) return;
    newProject(folder, QFileInfo(folder).fileName());
}

void MainWindow::chooseOpenProject() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open a project folder"));
    if (!folder.isEmpty()) openProject(folder);
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About SnapID Studio"),
                       tr("SnapID Studio %1\nSnap-fit assembly error identification and recovery.")
                           .arg(QString::fromStdString(snapid::snapidVersionString())));
}

// ---------------------------------------------------------------------------------------------
// the cell

void MainWindow::stopCell() {
    _cell->stop();
    qCWarning(lcWindow, "Stop: the arm was told to stop");
}

bool MainWindow::runOneTrial() {
    if (_cell->needsUser()) {
        _statusBar->showMessage(tr("A safety stop is latched: acknowledge it (status bar) before the arm moves again"), 5000);
        return false;
    }
    static const std::vector<snapid::cell::PoseOffset> grid = snapid::cell::gridOffsets();
    const auto& offset = grid[QRandomGenerator::global()->bounded(static_cast<int>(grid.size()))];
    const QString id = QStringLiteral("live-%1").arg(++_liveTrialCount);
    if (!_cell->runTrial(id, offset, QRandomGenerator::global()->generate64())) {
        qCWarning(lcWindow, "A trial is already running");
        return false;
    }
    for (ViewDock* d : _docks) d->liveTrialStarted();
    qCInfo(lcWindow, "Trial %s started at dx %.2f mm, dθz %.2f°", qPrintable(id), offset.dx_mm, offset.dtheta_z_deg);
    return true;
}

bool MainWindow::openCellDescription(const QString& fileOrVirtual) {
    if (_cell->isBusy() || _cell->isConnecting()) {
        reportError(tr("Cannot change the cell"), tr("A trial is running or a cell is connecting: stop it first"));
        return false;
    }
    snapid::cell::CellDescription description;
    try {
        description = snapid::cell::cellDescriptionFromArgument(fileOrVirtual.toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Cannot open the cell description"), QString::fromStdString(e.what()));
        return false;
    }
    if (fileOrVirtual != QLatin1String("virtual")) addRecentCell(QFileInfo(fileOrVirtual).absoluteFilePath());
    qCInfo(lcWindow, "Cell: opening '%s' (%s)", description.name.c_str(), qPrintable(fileOrVirtual));
    _cellFile = fileOrVirtual;
    const bool ok = _cell->openCell(description);
    _statusBar->setSafetyLimits(_cell->safetyLimits());
    _statusBar->showCell(*_cell);
    updateCellSelector();
    return ok;
}

void MainWindow::chooseCellDescription() {
    const QStringList recent = recentCells();
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a Cell Description"),
                                                      recent.isEmpty() ? QString() : QFileInfo(recent.first()).path(),
                                                      tr("Cell descriptions (*.json);;All files (*)"));
    if (!file.isEmpty()) openCellDescription(file);
}

void MainWindow::fillRecentCellsMenu() {
    _recentCellsMenu->clear();
    for (const QString& file : recentCells())
        _recentCellsMenu->addAction(QFileInfo(file).fileName(), this, [this, file] { openCellDescription(file); })
            ->setToolTip(file);
    _recentCellsMenu->setToolTipsVisible(true);
    if (_recentCellsMenu->isEmpty()) _recentCellsMenu->addAction(tr("(none)"))->setEnabled(false);
}

void MainWindow::updateCellSelector() {
    if (!_cellBox) return;
    const QSignalBlocker block(_cellBox);
    _cellBox->clear();
    _cellBox->addItem(tr("Virtual cell"), QStringLiteral("virtual"));
    _cellBox->addItem(tr("Cell description…"));
    _cellBox->setItemData(kDescriptionRow, tr("Opens a cell description file (a UR3 and its FT300, real or emulated)"),
                          Qt::ToolTipRole);
    for (const QString& file : recentCells()) {
        _cellBox->addItem(QFileInfo(file).completeBaseName(), file);
        _cellBox->setItemData(_cellBox->count() - 1, file, Qt::ToolTipRole);
    }
    const int open = _cell->kind() == CellSession::Kind::Virtual && _cellFile == QLatin1String("virtual")
                         ? kVirtualRow
                         : _cellBox->findData(QFileInfo(_cellFile).absoluteFilePath());
    _cellBox->setCurrentIndex(open >= 0 ? open : kVirtualRow);
}

void MainWindow::onCellOpened() {
    _statusBar->setSafetyLimits(_cell->safetyLimits());
    _statusBar->showCell(*_cell);
    _runTrial->setEnabled(!_cell->isBusy());
    _liveViewsNeedUpdate = true;
    if (_cell->kind() == CellSession::Kind::Virtual) {
        qCInfo(lcWindow, "Cell: the virtual cell");
    } else {
        const QString line = tr("Cell '%1' connected: %2")
                                 .arg(QString::fromStdString(_cell->description().name), _cell->robotName());
        qCInfo(lcWindow, "%s", qPrintable(line));
        _statusBar->showMessage(line, 10000);
    }
    updateCellSelector();
}

void MainWindow::onSnapshotTimer() {
    _statusBar->showCell(*_cell);
    // Idle virtual cells do not move: the views get one more snapshot after a trial, then none. A
    // connected UR3's sensor streams all the time.
    const bool streaming = _cell->kind() == CellSession::Kind::Ur3 && _cell->robotConnected();
    if (!_cell->isBusy() && !_liveViewsNeedUpdate && !streaming) return;
    _liveViewsNeedUpdate = _cell->isBusy();
    const CellSnapshot snapshot = _cell->takeSnapshot();
    for (ViewDock* d : _docks) d->showSnapshot(snapshot);
}

void MainWindow::onTrialFinished(const TrialRunResult& result) {
    _liveViewsNeedUpdate = true;
    switch (result.end) {
    case TrialRunResult::End::Completed: {
        const auto& trial = result.trial->trial;
        for (ViewDock* d : _docks) d->liveTrialRecorded(*result.trial);
        qCInfo(lcWindow, "Trial %s: %s, state %s", qPrintable(result.id), trial.outcome ? trial.outcome->c_str() : "?",
               trial.state ? qPrintable(QString::number(*trial.state)) : "unlabelled");
        break;
    }
    case TrialRunResult::End::Stopped:
        qCWarning(lcWindow, "Trial %s stopped: %s", qPrintable(result.id), qPrintable(result.message));
        break;
    case TrialRunResult::End::Failed:
        reportError(tr("The trial failed"), tr("Trial %1: %2").arg(result.id, result.message));
        break;
    }
}

} // namespace snapid::studio
