// SPDX-License-Identifier: Apache-2.0
// What guides a new user: the getting-started checklist at a first start, the workflows on the
// toolbar in their order, dock names shown as written, the Messages dock following the newest line,
// Retrain & Deploy saying why it is disabled, GUI stalls kept out of the Messages dock.
#include "GuiTestBase.h"

#include "GuiStallMonitor.h"
#include "MainWindow.h"
#include "StudioTranslations.h"
#include "ViewDock.h"
#include "workflows/WorkflowContext.h"

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTabBar>
#include <QThread>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

using snapid::studio::MainWindow;

class TestStudioGuidance : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_guidance"));
        QVERIFY(_dir.isValid());
        _project = _dir.filePath(QStringLiteral("grid"));
        writeProjectWithDataset(_project, QStringLiteral("Grid"));
    }
    void init() { QSettings().clear(); }

    void aFirstStartShowsTheChecklistAndItTicksTheSteps() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("startChecklist"));
        QVERIFY(dock);
        QTRY_VERIFY(dock->isVisible() && !dock->visibleRegion().isEmpty()); // in front
        const auto tick = [&](int step) {
            return dock->findChild<QLabel*>(QStringLiteral("startStepTick%1").arg(step))->text();
        };
        QCOMPARE(tick(1), QStringLiteral("○"));
        // Each step's button is the window's action (New Project, Collect Data, Retrain, Run).
        QStringList buttons;
        for (auto* button : dock->findChildren<QToolButton*>()) buttons << button->defaultAction()->objectName();
        for (const char* name : {"newProjectAction", "openProjectAction", "collectDataAction", "retrainDeployAction",
                                 "runInsertionAction"})
            QVERIFY2(buttons.contains(QLatin1String(name)), name);

        QVERIFY(window.openProject(_project)); // a project with a dataset of trials, no model
        QCOMPARE(tick(1), QStringLiteral("✔"));
        QCOMPARE(tick(2), QStringLiteral("✔"));
        QCOMPARE(tick(3), QStringLiteral("○"));
    }

    // The last step's tick is the context's answer (the Run workflow gives it), not a look into
    // the Run dock: set, it ticks; another project without a seated run clears it.
    void theRunStepFollowsTheContextsAnswer() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* context = window.findChild<snapid::studio::WorkflowContext*>();
        QVERIFY(context);
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("startChecklist"));
        const auto tick = [&] { return dock->findChild<QLabel*>(QStringLiteral("startStepTick4"))->text(); };
        QVERIFY(window.openProject(_project));
        QCOMPARE(tick(), QStringLiteral("○"));
        QSignalSpy changed(context, &snapid::studio::WorkflowContext::anyRunSeatedChanged);
        context->setAnyRunSeated(true);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(tick(), QStringLiteral("✔"));
        const QString other = _dir.filePath(QStringLiteral("other"));
        writeProjectWithDataset(other, QStringLiteral("Other"));
        QVERIFY(window.openProject(other));
        QTRY_VERIFY(!context->anyRunSeated());
        QCOMPARE(tick(), QStringLiteral("○"));
    }

    // In Japanese (longer button texts) the steps' buttons wrap within the dock: no horizontal
    // scrolling, none cut (the 1280x800 run of this suite is the narrow case).
    void theChecklistsButtonsFitTheDockInJapanese() {
        snapid::studio::StudioTranslations translations;
        QVERIFY(!translations.install(QLocale(QStringLiteral("ja"))).isEmpty());
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("startChecklist"));
        QTRY_VERIFY(dock->isVisible() && !dock->visibleRegion().isEmpty());
        QTest::qWait(100); // the checklist is sized to its steps a turn after it is shown
        auto* scroll = dock->findChild<QScrollArea*>();
        QVERIFY(scroll);
        QVERIFY2(scroll->horizontalScrollBar()->maximum() == 0,
                 qPrintable(QStringLiteral("the checklist scrolls %1 px in a %2 px dock")
                                .arg(scroll->horizontalScrollBar()->maximum())
                                .arg(scroll->viewport()->width())));
        const QList<QToolButton*> buttons = dock->findChildren<QToolButton*>();
        QVERIFY(buttons.size() >= 5);
        for (const QToolButton* button : buttons) {
            const QRect shown(button->mapTo(scroll->viewport(), QPoint(0, 0)), button->size());
            QVERIFY2(shown.left() >= 0 && shown.right() < scroll->viewport()->width(),
                     qPrintable(button->text() + QStringLiteral(" leaves the dock")));
            QVERIFY2(button->width() >= button->sizeHint().width(), qPrintable(button->text() + QStringLiteral(" is cut")));
        }
    }

    void aLaterStartDoesNotShowTheChecklist() {
        {
            MainWindow first;
            QVERIFY(first.openProject(_project)); // now a recent project
        }
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTest::qWait(100);
        QVERIFY(!window.findChild<QDockWidget*>(QStringLiteral("startChecklist"))->isVisible());
    }

    void theToolbarHoldsTheWorkflowsInTheirOrder() {
        MainWindow window;
        QStringList names;
        for (QAction* action : window.mainToolBar()->actions())
            if (!action->objectName().isEmpty()) names << action->objectName();
        // Stop first, then the path, then Run One Trial (a trial recorded nowhere) after it.
        const QStringList path{QStringLiteral("stopAction"), QStringLiteral("collectDataAction"),
                               QStringLiteral("retrainDeployAction"), QStringLiteral("runInsertionAction"),
                               QStringLiteral("runTrialAction")};
        int last = -1;
        for (const QString& name : path) {
            const int at = names.indexOf(name);
            QVERIFY2(at > last, qPrintable(name + QStringLiteral(" in ") + names.join(QLatin1Char(' '))));
            last = at;
        }
        auto* runTrial = window.findChild<QAction*>(QStringLiteral("runTrialAction"));
        QVERIFY2(runTrial->toolTip().contains(QStringLiteral("not recorded")), qPrintable(runTrial->toolTip()));
    }

    void theViewMenuAndTheTabsShowDockTitlesAsWritten() {
        // A '&' in a dock title is taken as a mnemonic by the View menu's action and by the tab of a
        // tabified dock ("Retrain _De…"), while the title bar draws it: no dock title has one.
        MainWindow window;
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
            QVERIFY2(!dock->windowTitle().contains(QLatin1Char('&')), qPrintable(dock->windowTitle()));
            QCOMPARE(dock->toggleViewAction()->text(), dock->windowTitle());
        }
        auto* report = window.findChild<QDockWidget*>(QStringLiteral("retrainReport"));
        QCOMPARE(report->windowTitle(), QStringLiteral("Retrain and Deploy"));
        auto* settings = window.findChild<QDockWidget*>(QStringLiteral("trainingSettings"));
        window.tabifyDockWidget(settings, report);
        settings->show();
        report->show();
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QStringList tabs;
        for (const QTabBar* bar : window.findChildren<QTabBar*>())
            for (int i = 0; i < bar->count(); ++i) tabs << bar->tabText(i);
        QVERIFY2(tabs.contains(QStringLiteral("Retrain and Deploy")), qPrintable(tabs.join(QLatin1Char('|'))));
    }

    void theMessagesDockFollowsTheNewestLineAfterAResize() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* text = window.dock(QStringLiteral("messageLog"))->findChild<QPlainTextEdit*>();
        QVERIFY(text);
        QScrollBar* bar = text->verticalScrollBar();
        for (int i = 0; i < 100; ++i) qInfo("line %d", i);
        QTRY_VERIFY(bar->maximum() > 0);
        QTRY_COMPARE(bar->value(), bar->maximum());
        window.resize(window.width() - 200, window.height() - 150); // the dock gets another size
        QTest::qWait(100);
        QCOMPARE(bar->value(), bar->maximum());
        for (int i = 0; i < 20; ++i) qInfo("after %d", i);
        QTRY_VERIFY(text->toPlainText().contains(QStringLiteral("after 19")));
        QCOMPARE(bar->value(), bar->maximum());
        // Scrolled up by the user: it stays where the user is.
        bar->triggerAction(QAbstractSlider::SliderPageStepSub);
        const int up = bar->value();
        qInfo("one more");
        QTRY_VERIFY(text->toPlainText().contains(QStringLiteral("one more")));
        QCOMPARE(bar->value(), up);
    }

    void theDockTabsShowWholeTitles() {
        // Every dock open, so that the right-hand areas hold many tabs, at the smaller screen.
        MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        for (QDockWidget* dock : window.findChildren<QDockWidget*>()) dock->show();
        QTest::qWait(200);
        int tabs = 0;
        for (const QTabBar* bar : window.findChildren<QTabBar*>()) {
            if (bar->parent() != &window || !bar->isVisible()) continue; // the docks' own tab bars
            for (int i = 0; i < bar->count(); ++i, ++tabs) {
                const int text = bar->fontMetrics().horizontalAdvance(bar->tabText(i));
                QVERIFY2(bar->tabRect(i).width() > text,
                         qPrintable(QStringLiteral("%1: %2 px for %3 px").arg(bar->tabText(i)).arg(bar->tabRect(i).width()).arg(text)));
            }
        }
        QVERIFY(tabs >= 4);
    }

    void retrainSaysWhyItIsDisabled() {
        MainWindow window;
        auto* action = window.findChild<QAction*>(QStringLiteral("retrainDeployAction"));
        QVERIFY(!action->isEnabled());
        QVERIFY2(action->toolTip().contains(QStringLiteral("open or create a project")), qPrintable(action->toolTip()));
        QVERIFY(window.openProject(_project));
        QVERIFY(action->isEnabled());
        QVERIFY2(action->toolTip().contains(QStringLiteral("acceptance gate")), qPrintable(action->toolTip()));
    }

    void aStalledGuiThreadIsNotReportedInTheMessagesDock() {
        // "GUI thread blocked for 57 ms" is a developer's diagnostic: counted, not shown to the user.
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY(window.stallMonitor().tickCount() > 2); // monitoring since the first frame
        const int before = window.stallMonitor().stallCount();
        QThread::msleep(static_cast<unsigned long>(3 * snapid::studio::GuiStallMonitor::kStallThreshold_ms));
        QTRY_VERIFY(window.stallMonitor().stallCount() > before);
        auto* text = window.dock(QStringLiteral("messageLog"))->findChild<QPlainTextEdit*>();
        QTest::qWait(50);
        QVERIFY2(!text->toPlainText().contains(QStringLiteral("blocked")), qPrintable(text->toPlainText().right(300)));
    }

private:
    QTemporaryDir _dir;
    QString _project;
};

QTEST_MAIN(TestStudioGuidance)
#include "tst_studio_guidance.moc"
