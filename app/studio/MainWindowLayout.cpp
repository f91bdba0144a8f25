// SPDX-License-Identifier: Apache-2.0
// Where the docks go: the default arrangement and sizes, and the layout kept in QSettings.
#include "MainWindow.h"

#include "ViewDock.h"
#include "workflows/WorkflowContext.h"

#include <QDockWidget>
#include <QScreen>
#include <QSettings>

namespace snapid::studio {

namespace {
constexpr int kLayoutVersion = 1;
const char* kGeometryKey = "window/geometry";
const char* kStateKey = "window/state";
} // namespace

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
    // Two rows on the right: the 3-D view, the F/T plot and the scores above, the tree editor alone
    // below, across the whole width: a tree's root and its children are far apart (the subtrees
    // under them are wide), and beside the inspector only the whole width shows them legibly.
    // The Getting started checklist (when shown) above the trial browser, not a tab in front of it:
    // the trials a campaign records show up while the next step stays in view.
    QDockWidget* checklist = findChild<QDockWidget*>(QStringLiteral("startChecklist"), Qt::FindDirectChildrenOnly);
    if (checklist) {
        checklist->setFloating(false);
        addDockWidget(Qt::LeftDockWidgetArea, checklist, Qt::Vertical);
    }
    addDockWidget(Qt::LeftDockWidgetArea, browser, Qt::Vertical);
    addDockWidget(Qt::RightDockWidgetArea, viewer);
    splitDockWidget(viewer, tree, Qt::Vertical);
    splitDockWidget(viewer, plot, Qt::Horizontal);
    splitDockWidget(plot, scatter, Qt::Horizontal);
    addDockWidget(Qt::BottomDockWidgetArea, log);
    // The workflows' docks open as tabs beside a view, never as another row: a row of its own would
    // need more height than the screen has once several are open. A dock may name the view it goes
    // with (the property kTabbedWithProperty, a view's object name): the Run dock goes with the wide
    // tree editor's row, where its list of runs stands beside the run's controls.
    for (QDockWidget* workflowDock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) {
        if (_docks.contains(static_cast<ViewDock*>(workflowDock)) || workflowDock == checklist) continue;
        workflowDock->setFloating(false);
        const Qt::DockWidgetArea area = dockWidgetArea(workflowDock);
        ViewDock* named = dock(workflowDock->property(kTabbedWithProperty).toString());
        tabifyDockWidget(named                                ? named
                         : area == Qt::BottomDockWidgetArea ? log
                         : area == Qt::LeftDockWidgetArea   ? browser
                                                            : scatter,
                         workflowDock);
    }
    _defaultSizesPending = true;
}

void MainWindow::keepDefaultLayout() { _defaultState = saveState(kLayoutVersion); }

void MainWindow::applyDefaultSizes() {
    // Shares of the window's size (it follows the font and the screen), applied once it has one.
    const int w = width(), h = height();
    const int line = fontMetrics().height();
    const int browser = w * 24 / 100, right = w - browser;
    // The F/T plot the widest of the upper row: its legend's entries and status are one line.
    resizeDocks({dock(QStringLiteral("trialBrowser")), dock(QStringLiteral("partViewer")), dock(QStringLiteral("ftPlot")),
                 dock(QStringLiteral("scoreScatter"))},
                {browser, right * 26 / 100, right * 46 / 100, right * 28 / 100}, Qt::Horizontal);
    resizeDocks({dock(QStringLiteral("partViewer")), dock(QStringLiteral("treeEditor"))}, {h * 42 / 100, h * 40 / 100},
                Qt::Vertical);
    resizeDocks({dock(QStringLiteral("messageLog"))}, {line * 6}, Qt::Vertical);
    _defaultSizesPending = false;
}

void MainWindow::saveLayout() const {
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState(kLayoutVersion));
}

void MainWindow::restoreLayout() {
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        // A first start: a size from the font, at most nine tenths of the screen; a screen narrower
        // than that (1280 px) gives its whole width, which the three views above the tree need.
        const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
        QSize size(em * 150, fontMetrics().height() * 56);
        if (const QScreen* screen = this->screen()) {
            const QSize available = screen->availableSize();
            size = size.boundedTo(QSize(size.width() > available.width() ? available.width() : available.width() * 9 / 10,
                                        available.height() * 9 / 10));
        }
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

} // namespace snapid::studio
