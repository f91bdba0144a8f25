// SPDX-License-Identifier: Apache-2.0
// The window itself: construction, the views' docks, first-frame and language events, trial images.
#include "MainWindow.h"
#include "CoreMessageText.h"

#include "MainWindowLog.h"
#include "MessageLog.h"
#include "ScreenFit.h"
#include "StudioStatusBar.h"
#include "ViewDocks.h"
#include "WheelFocusGuard.h"
#include "workflows/Workflows.h"

#include "method/BuildInfo.h"

#include <QApplication>
#include <QBuffer>
#include <QDockWidget>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QTabBar>
#include <QWindow>
#include <QtConcurrent/QtConcurrentRun>

namespace snapid::studio {

Q_LOGGING_CATEGORY(lcWindow, "snapid.studio")

namespace {
constexpr int kSnapshotPeriod_ms = 33; // ~30 Hz: the live views' update rate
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
    connectCellSession();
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
    keepDefaultLayout();
    retranslateUi();
    restoreLayout();
    new ScreenFitGuard(*this); // docks and restored geometries never take the window off its screen
    qApp->installEventFilter(new WheelFocusGuard(this)); // scrolling a dock changes no spin box

    _snapshotTimer.setInterval(kSnapshotPeriod_ms);
    connect(&_snapshotTimer, &QTimer::timeout, this, &MainWindow::onSnapshotTimer);
    _snapshotTimer.start();
    // Measured from the first frame on: building the window is start-up, not a blocked GUI.
    connect(this, &MainWindow::firstFrameShown, &_stallMonitor, &GuiStallMonitor::start);

    qCInfo(lcWindow).noquote() << tr("SnapID Studio %1 started").arg(QStringLiteral(SNAPID_VERSION));
    if (_options.cell != QLatin1String("virtual")) openCellDescription(_options.cell);
    else qCInfo(lcWindow).noquote() << tr("Cell: the virtual cell");
}

MainWindow::~MainWindow() {
    _snapshotTimer.stop();
    _stallMonitor.stop();
    _cell->stop();
    // The docks reference the documents: delete them before the documents go.
    qDeleteAll(_docks);
    _docks.clear();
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

ViewDock* MainWindow::dock(const QString& objectName) const {
    for (ViewDock* d : _docks)
        if (d->objectName() == objectName) return d;
    return nullptr;
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::childEvent(QChildEvent* event) {
    // The tabs of tabified docks: the layout makes their bars eliding ("S…", "Retrain …" with the
    // workflow docks open); whole titles with scroll buttons read better than initials.
    if (event->type() == QEvent::ChildPolished)
        if (auto* bar = qobject_cast<QTabBar*>(event->child())) {
            bar->setElideMode(Qt::ElideNone);
            bar->setUsesScrollButtons(true);
        }
    QMainWindow::childEvent(event);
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

void MainWindow::reportError(const QString& title, const QString& message) {
    // Callers pass a core exception's what() as it came: its translation is made here, once.
    const QString text = coreMessageText(message.toStdString());
    qCWarning(lcWindow).noquote() << QStringLiteral("%1: %2").arg(title, text);
    if (_interactive) QMessageBox::critical(this, title, text);
}

void MainWindow::addWorkflowDock(QDockWidget* dock, Qt::DockWidgetArea area) {
    makeDockScrollable(*dock); // a tall panel scrolls rather than growing the window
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

} // namespace snapid::studio
