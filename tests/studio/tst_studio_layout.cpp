// SPDX-License-Identifier: Apache-2.0
// The window's layout on the screen it gets (run at 1600x1000 and 1280x800, see CMakeLists.txt):
// every dock open at once, a restored geometry larger than the screen, and Reset Layout. The
// window must stay within the screen and no visible dock may overlap another.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QtTest>

using snapid::studio::MainWindow;

namespace {

QList<QDockWidget*> visibleDocks(const MainWindow& window) {
    QList<QDockWidget*> docks;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>())
        // A dock behind another's tab is moved outside the window: it shows nothing.
        if (dock->isVisible() && !dock->isFloating() && !dock->visibleRegion().isEmpty()) docks << dock;
    return docks;
}

QRect inWindow(const QWidget* widget, const QWidget* window) {
    return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

/// Empty when the window is within the screen and no visible dock overlaps another, the status bar
/// or leaves the window; else what is wrong.
QString layoutProblems(const MainWindow& window) {
    QStringList problems;
    const QRect screen = window.screen()->availableGeometry();
    if (!screen.contains(window.frameGeometry()))
        problems << QStringLiteral("window %1,%2 %3x%4 leaves the screen %5x%6")
                        .arg(window.frameGeometry().x())
                        .arg(window.frameGeometry().y())
                        .arg(window.frameGeometry().width())
                        .arg(window.frameGeometry().height())
                        .arg(screen.width())
                        .arg(screen.height());
    const QList<QDockWidget*> docks = visibleDocks(window);
    const QRect inside = window.rect();
    const QRect status = inWindow(window.statusBar(), &window);
    for (int i = 0; i < docks.size(); ++i) {
        const QRect a = inWindow(docks[i], &window);
        if (!inside.contains(a))
            problems << docks[i]->objectName() + QStringLiteral(" (%1,%2 %3x%4) leaves the window (%5x%6)")
                                                     .arg(a.x())
                                                     .arg(a.y())
                                                     .arg(a.width())
                                                     .arg(a.height())
                                                     .arg(inside.width())
                                                     .arg(inside.height());
        if (a.intersects(status)) problems << docks[i]->objectName() + QStringLiteral(" overlaps the status bar");
        if (docks[i]->widget() && (docks[i]->widget()->width() < docks[i]->widget()->minimumSizeHint().width() ||
                                   docks[i]->widget()->height() < docks[i]->widget()->minimumSizeHint().height()))
            problems << docks[i]->objectName() + QStringLiteral(" is smaller than its contents' minimum");
        for (int j = i + 1; j < docks.size(); ++j)
            if (a.intersects(inWindow(docks[j], &window)))
                problems << docks[i]->objectName() + QStringLiteral(" overlaps ") + docks[j]->objectName();
    }
    return problems.join(QStringLiteral("; "));
}

void settle() {
    QTest::qWait(300); // the layout and the geometry clamp run from queued events
}

} // namespace

class TestStudioLayout : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() { setUpIsolatedSettings(QStringLiteral("tst_studio_layout")); }
    void init() { QSettings().clear(); }

    void everyDockOpenFitsTheScreen() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        settle();
        QVERIFY2(layoutProblems(window).isEmpty(), qPrintable(layoutProblems(window)));
        // The tree editor's canvas has room beside its inspector (at least 300 px on a 1600 px
        // screen, 240 px on a 1280 px one), the inspector shows whole, and neither can be folded away.
        auto* splitter = window.dock(QStringLiteral("treeEditor"))->findChild<QSplitter*>();
        QVERIFY(splitter);
        QVERIFY(!splitter->childrenCollapsible());
        const int canvasFloor = window.screen()->availableGeometry().width() >= 1600 ? 300 : 240;
        const QString widths = QStringLiteral("canvas %1 px, inspector %2 px (its minimum %3)")
                                   .arg(splitter->widget(0)->width())
                                   .arg(splitter->widget(1)->width())
                                   .arg(splitter->widget(1)->minimumSizeHint().width());
        QVERIFY2(splitter->widget(0)->width() >= canvasFloor, qPrintable(widths));
        QVERIFY2(splitter->widget(1)->isVisible() &&
                     splitter->widget(1)->width() >= splitter->widget(1)->minimumSizeHint().width(),
                 qPrintable(widths));
        // One dock after the other, as a user opens them from the View menu, then all at once.
        const QList<QDockWidget*> docks = window.findChildren<QDockWidget*>();
        QVERIFY(docks.size() >= 9);
        for (QDockWidget* dock : docks) {
            dock->show();
            dock->raise();
            settle();
            QVERIFY2(layoutProblems(window).isEmpty(),
                     qPrintable(dock->objectName() + QStringLiteral(" opened: ") + layoutProblems(window)));
        }
        for (QDockWidget* dock : docks) QVERIFY2(dock->isVisible() || !dock->isFloating(), qPrintable(dock->objectName()));
    }

    void aRestoredGeometryLargerThanTheScreenIsFitted() {
        const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
        {
            QMainWindow big; // a geometry saved on a larger screen
            big.setGeometry(screen.x() + 40, screen.y() + 30, screen.width() + 400, screen.height() + 433);
            QSettings().setValue(QStringLiteral("window/geometry"), big.saveGeometry());
        }
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        settle();
        QVERIFY2(layoutProblems(window).isEmpty(), qPrintable(layoutProblems(window)));
    }

    void resetLayoutAfterEveryDockFitsAndShowsTheViews() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) dock->show();
        settle();
        QMetaObject::invokeMethod(&window, [&window] {
            for (QAction* action : window.findChildren<QAction*>())
                if (action->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0)) action->trigger();
        });
        settle();
        QVERIFY2(layoutProblems(window).isEmpty(), qPrintable(layoutProblems(window)));
        // The default layout shows the six views and no workflow dock.
        QCOMPARE(visibleDocks(window).size(), window.docks().size());
    }
};

QTEST_MAIN(TestStudioLayout)
#include "tst_studio_layout.moc"
