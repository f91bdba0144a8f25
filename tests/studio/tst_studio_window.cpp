// SPDX-License-Identifier: Apache-2.0
// The main window driven as a user would: docks, the trial browser on a simulated dataset,
// selection both ways, exclude with undo/redo, layout across a restart, Stop, a bad project.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "SafetyStopBar.h"
#include "project/Project.h"
#include "StudioStatusBar.h"
#include "ViewDock.h"

#include "cell/VirtualCell.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialTableModel.h"

#if __has_include("ftplot/FtPlotWidget.h")
#include "ftplot/FtPlotWidget.h"
#define SNAPID_TEST_FTPLOT 1
#endif

#include <QAction>
#include <QDir>
#include <QLineEdit>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTableView>
#include <QPushButton>
#include <QtTest>

#include <fstream>

using snapid::studio::MainWindow;
using snapid::studio::TrialRunResult;
using snapid::widgets::TrialBrowserWidget;
using snapid::widgets::TrialTableModel;

namespace {
const QStringList kDockNames{QStringLiteral("trialBrowser"), QStringLiteral("partViewer"),
                             QStringLiteral("ftPlot"),       QStringLiteral("scoreScatter"),
                             QStringLiteral("treeEditor"),   QStringLiteral("messageLog")};

TrialBrowserWidget* browserOf(const MainWindow& window) {
    return window.dock(QStringLiteral("trialBrowser"))->findChild<TrialBrowserWidget*>();
}

void clickRow(QTableView* table, int row, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    const QRect rect = table->visualRect(table->model()->index(row, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, modifiers, rect.center());
}

// Shortcuts need an active window: show, activate, and wait for both.
bool showAndActivate(QWidget& window) {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    window.activateWindow();
    return QTest::qWaitForWindowActive(&window);
}

bool armMoving(MainWindow& window) {
    return window.cellSession().virtualCell().inspect(
        [](const snapid::cell::VirtualCellWorld& world) { return world.isMoving(); });
}
} // namespace

class TestStudioWindow : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_window"));
        QVERIFY(_projects.isValid());
        _projectFolder = _projects.filePath(QStringLiteral("grid"));
        writeProjectWithDataset(_projectFolder, QStringLiteral("Grid project"));
    }

    void init() {
        QSettings().clear(); // every case starts from a first start
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::NoButton);
    }

    void windowOpensWithEveryDock() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.docks().size(), kDockNames.size());
        QStringList viewMenuTexts;
        for (QAction* action : window.menuBar()->actions())
            if (action->menu() && action->text().contains(QStringLiteral("View")))
                for (QAction* item : action->menu()->actions()) viewMenuTexts << item->text();
        for (const QString& name : kDockNames) {
            snapid::studio::ViewDock* dock = window.dock(name);
            QVERIFY2(dock, qPrintable(name));
            QVERIFY2(dock->isVisible(), qPrintable(name));
            QVERIFY2(!dock->windowTitle().isEmpty(), qPrintable(name));
            QVERIFY2(viewMenuTexts.contains(dock->toggleViewAction()->text()), qPrintable(name));
            QVERIFY2(!dock->toggleViewAction()->shortcut().isEmpty(), qPrintable(name));
        }
        // The status bar: the virtual cell, no model yet, the virtual cell's limits in force.
        const auto* status = window.studioStatusBar();
        QVERIFY2(status->connectionText().contains(QStringLiteral("virtual")), qPrintable(status->connectionText()));
        QVERIFY2(status->modeText().contains(QStringLiteral("idle")), qPrintable(status->modeText()));
        QCOMPARE(status->modelText(), QStringLiteral("Model: none"));
        QVERIFY2(status->limitsText().contains(QStringLiteral("200 N")), qPrintable(status->limitsText()));
        QVERIFY(window.stopAction()->isEnabled());
        QVERIFY(dialogs().seen().isEmpty());
    }

    void trialBrowserListsTheDatasetAndSharesTheSelection() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_projectFolder));
        QVERIFY(window.windowTitle().contains(QStringLiteral("Grid project")));
        const auto& dataset = simulatedDataset();
        QCOMPARE(window.dataset()->trials.size(), dataset.trials.size());

        TrialBrowserWidget* browser = browserOf(window);
        QVERIFY(browser);
        QCOMPARE(browser->visibleTrialCount(), int(dataset.trials.size()));
        QTableView* table = browser->tableView();
        const QString secondId = table->model()->index(1, TrialTableModel::IdColumn).data().toString();
        QCOMPARE(secondId, QString::fromStdString(dataset.trials[1].id));

        // Browser -> TrialSelection: a click, then shift+click for a range.
        clickRow(table, 1);
        QCOMPARE(window.selection().selected(), QStringList{secondId});
        clickRow(table, 3, Qt::ShiftModifier);
        QCOMPARE(window.selection().selected().size(), 3);
        // TrialSelection -> browser (what a click in the scatter does).
        const QString lastId = QString::fromStdString(dataset.trials.back().id);
        window.selection().selectOne(lastId);
        QCOMPARE(browser->selectedTrialIds(), QStringList{lastId});

        // Filter: the state filter leaves only that state's trials.
        const int state = *dataset.trials.front().state;
        browser->setStateFilter(state);
        int expected = 0;
        for (const auto& trial : dataset.trials) expected += trial.state == state ? 1 : 0;
        QCOMPARE(browser->visibleTrialCount(), expected);
        browser->setStateFilter(-1);
        QTest::keyClicks(browser->filterEdit(), QString::fromStdString(dataset.trials[5].id));
        QCOMPARE(browser->visibleTrialCount(), 1);
    }

    void excludeWithUndoAndRedoIsSavedInTheProject() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QVERIFY(window.openProject(_projectFolder));
        TrialBrowserWidget* browser = browserOf(window);
        QTableView* table = browser->tableView();
        const QString id = table->model()->index(2, 0).data().toString();
        const auto savedExcluded = [&] {
            return snapid::project::Project::open(_projectFolder.toStdString()).excludedTrials("train");
        };

        clickRow(table, 2);
        QTest::keyClick(table, Qt::Key_Delete);
        QVERIFY(window.excludedTrials().contains(id));
        QVERIFY(table->model()->index(2, 0).data(TrialTableModel::ExcludedRole).toBool());
        QCOMPARE(savedExcluded(), std::set<std::string>{id.toStdString()});

        QTest::keySequence(&window, QKeySequence::Undo);
        QVERIFY(!window.excludedTrials().contains(id));
        QVERIFY(!table->model()->index(2, 0).data(TrialTableModel::ExcludedRole).toBool());
        QVERIFY(savedExcluded().empty());

        QTest::keySequence(&window, QKeySequence::Redo);
        QVERIFY(window.excludedTrials().contains(id));
        QCOMPARE(savedExcluded(), std::set<std::string>{id.toStdString()});

        // Include it back (Shift+Delete) and undo that: excluded again, exactly as before.
        table->setFocus();
        QTest::keyClick(table, Qt::Key_Delete, Qt::ShiftModifier);
        QVERIFY(window.excludedTrials().ids().isEmpty());
        window.undoStack().undo();
        QCOMPARE(window.excludedTrials().ids(), QSet<QString>{id});
        window.undoStack().undo();
        QVERIFY(window.excludedTrials().ids().isEmpty());
        QVERIFY(savedExcluded().empty());
    }

    void excludedTrialsAreReadBackFromTheProject() {
        auto project = snapid::project::Project::open(_projectFolder.toStdString());
        const std::string id = simulatedDataset().trials[4].id;
        project.setExcludedTrials("train", {id});
        project.save();
        MainWindow window;
        QVERIFY(window.openProject(_projectFolder));
        QCOMPARE(window.excludedTrials().ids(), QSet<QString>{QString::fromStdString(id)});
        QCOMPARE(window.undoStack().count(), 0); // loading is not an edit
        project.setExcludedTrials("train", {});
        project.save();
    }

    void layoutAndProjectSurviveARestart() {
        QSize size;
        {
            MainWindow window;
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QVERIFY(window.openProject(_projectFolder));
            window.resize(1400, 860);
            window.dock(QStringLiteral("scoreScatter"))->hide();
            window.dock(QStringLiteral("messageLog"))->setFloating(true);
            QTRY_COMPARE(window.size(), QSize(1400, 860));
            size = window.size();
            window.close(); // saves the layout
        }
        MainWindow window;
        window.openStartupProject(); // the last project reopens
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.project());
        QCOMPARE(QDir(QString::fromStdString(window.project()->folder().string())).absolutePath(),
                 QDir(_projectFolder).absolutePath());
        QVERIFY(!window.dock(QStringLiteral("scoreScatter"))->isVisible());
        QVERIFY(window.dock(QStringLiteral("messageLog"))->isFloating());
        QVERIFY(window.dock(QStringLiteral("ftPlot"))->isVisible());
        QCOMPARE(window.size(), size);
    }

    void stopIsAlwaysEnabledAndStopsARunningTrial() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QVERIFY(window.stopAction()->isEnabled());
        QSignalSpy finished(&window.cellSession(), &snapid::studio::CellSession::trialFinished);

        QVERIFY(window.runOneTrial());
        QVERIFY(window.stopAction()->isEnabled());
        QVERIFY(!window.runTrialAction()->isEnabled()); // one trial at a time
        QTRY_VERIFY_WITH_TIMEOUT(armMoving(window), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(window.studioStatusBar()->modeText().contains(QStringLiteral("moving")), 2000);
        QVERIFY(window.stopAction()->isEnabled());
#ifdef SNAPID_TEST_FTPLOT
        // The live samples of the running trial reach the F/T plot through the snapshot timer.
        auto* plot = window.dock(QStringLiteral("ftPlot"))->findChild<snapid::widgets::FtPlotWidget*>();
        QVERIFY(plot);
        QTRY_VERIFY_WITH_TIMEOUT(plot->buffer().size() >= 10, 5000);
#endif

        QTest::keyClick(&window, Qt::Key_Escape); // Esc is Stop, wherever the focus is
        QVERIFY(finished.wait(5000));
        const auto result = finished.front().front().value<TrialRunResult>();
        QCOMPARE(result.end, TrialRunResult::End::Stopped);
        QVERIFY(!result.trial);
        QVERIFY(!armMoving(window));
        QVERIFY(window.stopAction()->isEnabled());
        QTRY_VERIFY(window.runTrialAction()->isEnabled());
        // The Stop latches: the status bar names it and offers the acknowledgement; no motion
        // starts until the user gives it.
        QVERIFY(window.cellSession().needsUser());
        auto* bar = window.studioStatusBar()->safetyStopBar();
        QTRY_VERIFY(bar->isVisible());
        QVERIFY2(bar->text().contains(QStringLiteral("Stop pressed")), qPrintable(bar->text()));
        auto* acknowledge = bar->findChild<QPushButton*>(QStringLiteral("acknowledgeSafetyStopButton"));
        QVERIFY(acknowledge);
        QVERIFY2(acknowledge->text().contains(QStringLiteral("Stop pressed")), qPrintable(acknowledge->text()));
        QVERIFY(!window.runOneTrial());
        QVERIFY(!window.cellSession().isBusy());
        QTRY_VERIFY(acknowledge->isEnabled());
        QTest::mouseClick(acknowledge, Qt::LeftButton);
        QVERIFY(!window.cellSession().needsUser());
        QTRY_VERIFY(!bar->isVisible());
        QVERIFY(window.runOneTrial());
        QTest::keyClick(&window, Qt::Key_Escape);
        QTRY_VERIFY(!window.cellSession().isBusy());
        QVERIFY(dialogs().seen().isEmpty());
    }

    void badProjectJsonShowsAClearError() {
        QTemporaryDir dir;
        {
            std::ofstream out((dir.path() + QStringLiteral("/project.json")).toStdString());
            out << R"({"format": "snapid-project", "version": "one", "name": "broken"})";
        }
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(!window.openProject(dir.path()));
        QVERIFY(dialogs().waitForDialog());
        const auto& seen = dialogs().seen().front();
        QCOMPARE(seen.className, QStringLiteral("QMessageBox"));
        QVERIFY2(seen.text.contains(QStringLiteral("project.json")), qPrintable(seen.text));
        QVERIFY2(seen.text.contains(QStringLiteral("project.json: version:")), qPrintable(seen.text));
        QVERIFY(!window.project());
    }

    void newProjectCreatesAnEmptyProject() {
        MainWindow window;
        const QString folder = _projects.filePath(QStringLiteral("fresh"));
        QVERIFY(window.newProject(folder, QStringLiteral("Fresh")));
        QVERIFY(QFileInfo(folder + QStringLiteral("/project.json")).isFile());
        QVERIFY(QFileInfo(folder + QStringLiteral("/datasets")).isDir());
        QVERIFY(QFileInfo(folder + QStringLiteral("/models")).isDir());
        QVERIFY(!window.dataset());
        QCOMPARE(browserOf(window)->visibleTrialCount(), 0);
        // Creating again in the same folder is refused with a dialog naming the file.
        QVERIFY(!window.newProject(folder, QStringLiteral("Again")));
        QVERIFY(dialogs().waitForDialog());
        QVERIFY(dialogs().seen().front().text.contains(QStringLiteral("project.json")));
    }

private:
    QTemporaryDir _projects;
    QString _projectFolder;
};

QTEST_MAIN(TestStudioWindow)
#include "tst_studio_window.moc"
