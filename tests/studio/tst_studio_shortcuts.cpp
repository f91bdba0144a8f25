// SPDX-License-Identifier: Apache-2.0
// Every keyboard shortcut of the window, listed per context, and none ambiguous: Qt fires neither
// of two actions that share a key within one focus chain (the tree editor's Ctrl+Z and Ctrl+R did
// so against the window's Undo and Run One Trial). Edit > Undo (Ctrl+Z) reaches the tree edits
// while the tree editor has the focus, and the window's own edits elsewhere.
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "MainWindow.h"
#include "ViewDock.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeEditorWidget.h"
#include "trialbrowser/TrialBrowserWidget.h"

#include <QAction>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWidget>
#include <QtTest>

using snapid::studio::MainWindow;

namespace {

/// Where a shortcut is live: the whole window, or one widget and (WidgetWithChildren) its children.
struct Binding {
    QString key;
    QString action;
    const QAction* pointer = nullptr;
    QWidget* scope = nullptr;
    bool withChildren = true;
};

QString describe(const QWidget* w) {
    return w->objectName().isEmpty() ? QString::fromLatin1(w->metaObject()->className()) : w->objectName();
}

bool covers(const Binding& outer, const QWidget* w) {
    return outer.scope == w || (outer.withChildren && outer.scope->isAncestorOf(w));
}

} // namespace

class TestStudioShortcuts : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() { setUpIsolatedSettings(QStringLiteral("tst_studio_shortcuts")); }

    void ctrlZUndoesTheEditOfTheViewThatHasTheFocus() {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("grid"));
        snapid::test::createTrainedGridProject(project.toStdString(), "undo test");
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(project));
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        window.dock(QStringLiteral("treeEditor"))->raise(); // in front of its tab neighbours
        window.dock(QStringLiteral("trialBrowser"))->raise();
        auto* editor = window.dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor && editor->hasModel());
        const auto rootLocked = [&] { return editor->model().phase(snapid::Phase::Assembly)->tree.root().locked; };

        // A tree edit, then a window edit (a trial excluded): one on each stack.
        QVERIFY(editor->setNodeLocked(snapid::Phase::Assembly, 0, true));
        QVERIFY(rootLocked());
        const QString trial = QString::fromStdString(window.dataset()->trials.front().id);
        window.excludeTrials({trial});
        QCOMPARE(window.undoStack().count(), 1);

        // Ctrl+Z in the tree canvas: the tree edit goes, the exclusion stays.
        editor->canvas()->setFocus();
        QTRY_VERIFY(editor->canvas()->hasFocus());
        QTest::keyClick(editor->canvas(), Qt::Key_Z, Qt::ControlModifier);
        QTRY_VERIFY(!rootLocked());
        QCOMPARE(window.undoStack().index(), 1);

        // Ctrl+Z in the trial browser: the window's exclusion goes; the tree's redo is still there.
        auto* browser = window.dock(QStringLiteral("trialBrowser"))->findChild<snapid::widgets::TrialBrowserWidget*>();
        QVERIFY(browser);
        browser->setFocus();
        QWidget* focused = QApplication::focusWidget();
        QVERIFY(focused && (focused == browser || browser->isAncestorOf(focused)));
        QTest::keyClick(focused, Qt::Key_Z, Qt::ControlModifier);
        QTRY_COMPARE(window.undoStack().index(), 0);
        QVERIFY(!rootLocked());
        QVERIFY(editor->undoStack()->canRedo());
    }

    void noShortcutIsAmbiguous() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        std::vector<Binding> bindings;
        for (QAction* action : window.findChildren<QAction*>()) {
            const QString name = action->text().remove(QLatin1Char('&')).section(QLatin1Char('\t'), 0, 0);
            for (const QKeySequence& key : action->shortcuts()) {
                if (key.isEmpty()) continue;
                for (QObject* o : action->associatedObjects()) {
                    auto* w = qobject_cast<QWidget*>(o);
                    if (!w) continue;
                    Binding b{key.toString(), name, action, w, true};
                    // A window shortcut is live wherever the focus is in the window, whichever widget
                    // (menu, tool bar) shows the action.
                    if (action->shortcutContext() == Qt::WindowShortcut ||
                        action->shortcutContext() == Qt::ApplicationShortcut)
                        b.scope = &window;
                    else if (action->shortcutContext() == Qt::WidgetShortcut)
                        b.withChildren = false;
                    bindings.push_back(b);
                }
            }
        }
        // Listed per context, so that a reader of the log sees every key of the Studio.
        std::sort(bindings.begin(), bindings.end(), [](const Binding& a, const Binding& b) {
            return std::tie(a.scope, a.key, a.action) < std::tie(b.scope, b.key, b.action);
        });
        bindings.erase(std::unique(bindings.begin(), bindings.end(),
                                   [](const Binding& a, const Binding& b) {
                                       return a.scope == b.scope && a.key == b.key && a.pointer == b.pointer;
                                   }),
                       bindings.end());
        for (const Binding& b : bindings)
            qInfo("%-28s %-16s %s", qPrintable(b.scope == &window ? QStringLiteral("window") : describe(b.scope)),
                  qPrintable(b.key), qPrintable(b.action));
        QVERIFY(bindings.size() > 20);
        QStringList ambiguous;
        for (size_t i = 0; i < bindings.size(); ++i)
            for (size_t j = i + 1; j < bindings.size(); ++j) {
                const Binding& a = bindings[i];
                const Binding& b = bindings[j];
                if (a.key != b.key || a.pointer == b.pointer) continue;
                if (covers(a, b.scope) || covers(b, a.scope))
                    ambiguous << QStringLiteral("%1: \"%2\" (%3) and \"%4\" (%5)")
                                     .arg(a.key, a.action, describe(a.scope), b.action, describe(b.scope));
            }
        QVERIFY2(ambiguous.isEmpty(), qPrintable(ambiguous.join(QLatin1Char('\n'))));
    }
};

QTEST_MAIN(TestStudioShortcuts)
#include "tst_studio_shortcuts.moc"
