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

    void liveTrialsAreAppendedToTheViewsAsAFullPushShowsThem() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_projectFolder));
        const snapid::Dataset full = *window.dataset();
        const std::string name = window.project()->activeDataset();
        QVERIFY(full.trials.size() >= 8);
        // A campaign's first trials (fewer than shown: a full push), then one more trial at a time.
        snapid::Dataset growing = full;
        growing.trials.resize(3);
        window.showDataset(name, growing);
        const QString early = QString::fromStdString(full.trials[1].id);
        const QString later = QString::fromStdString(full.trials[6].id);
        window.selection().select({early, later}, later); // `later` is not recorded yet
        TrialBrowserWidget* browser = browserOf(window);
        QSignalSpy resets(browser->tableModel(), &QAbstractItemModel::modelReset);
        QSignalSpy inserted(browser->tableModel(), &QAbstractItemModel::rowsInserted);
        const snapid::Dataset* shown = window.dataset();
        for (std::size_t n = 4; n <= full.trials.size(); ++n) {
            growing.trials.push_back(full.trials[n - 1]);
            window.showDataset(name, growing);
        }
        QCOMPARE(resets.count(), 0);
        QCOMPARE(inserted.count(), int(full.trials.size()) - 3);
        QCOMPARE(window.dataset(), shown); // the same object, grown
        QCOMPARE(window.dataset()->trials.size(), full.trials.size());
        QCOMPARE(browser->selectedTrialIds(), (QStringList{early, later}));
#ifdef SNAPID_TEST_FTPLOT
        auto* plot = window.dock(QStringLiteral("ftPlot"))->findChild<snapid::widgets::FtPlotWidget*>();
        plot->setMode(snapid::widgets::FtPlotWidget::Mode::Overlay);
        QCOMPARE(plot->overlayTrials(), (QStringList{early, later}));
        QTemporaryDir dir;
        QVERIFY(plot->exportCsv(dir.filePath(QStringLiteral("appended.csv"))));
#endif
        QStringList appendedRows;
        for (int row = 0; row < browser->tableModel()->rowCount(); ++row)
            for (int column = 0; column < TrialTableModel::ColumnCount; ++column)
                appendedRows << browser->tableModel()->index(row, column).data().toString();

        // The same dataset pushed whole (read again from the project) shows the same.
        QVERIFY(window.reloadDataset());
        QCOMPARE(resets.count(), 1);
        QStringList pushedRows;
        for (int row = 0; row < browser->tableModel()->rowCount(); ++row)
            for (int column = 0; column < TrialTableModel::ColumnCount; ++column)
                pushedRows << browser->tableModel()->index(row, column).data().toString();
        QCOMPARE(appendedRows, pushedRows);
        QCOMPARE(browser->selectedTrialIds(), (QStringList{early, later}));
#ifdef SNAPID_TEST_FTPLOT
        QVERIFY(plot->exportCsv(dir.filePath(QStringLiteral("pushed.csv"))));
        QFile a(dir.filePath(QStringLiteral("appended.csv"))), b(dir.filePath(QStringLiteral("pushed.csv")));
        QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
        const QByteArray appendedCsv = a.readAll();
        QVERIFY(appendedCsv.count('\n') > 100); // both trials' samples
        QCOMPARE(appendedCsv, b.readAll());
#endif
        // One trial handed alone (no copy of the dataset) is appended the same way; a second
        // trial of the same id, or one for another dataset, is refused.
        snapid::Trial extra = full.trials.back();
        extra.id = "extra";
        QVERIFY(!window.appendTrial("another", extra));
        QVERIFY(window.appendTrial(name, extra));
        QVERIFY(!window.appendTrial(name, extra));
        QCOMPARE(resets.count(), 1);
        QCOMPARE(inserted.count(), int(full.trials.size()) - 3 + 1);
        QCOMPARE(browser->tableModel()->trialIdAt(int(full.trials.size())), QStringLiteral("extra"));
        QCOMPARE(window.dataset()->trials.back().id, std::string("extra"));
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

    void livePlotMarksThePhasesWhileTheTrialRuns() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        auto* dock = window.dock(QStringLiteral("ftPlot"));
        auto* plot = dock->findChild<snapid::widgets::FtPlotWidget*>();
        QVERIFY(plot);
        // The active model's assembly t_span (the dock reads it from the model the window hands it).
        snapid::Model model;
        model.phases.emplace_back();
        model.phases.back().tSpanSeconds = 1.5;
        dock->setDocuments(nullptr, &model);
        QSignalSpy finished(&window.cellSession(), &snapid::studio::CellSession::trialFinished);
        QVERIFY(window.runOneTrial());

        // The assembly line and its cut-off appear while the trial still streams.
        QTRY_VERIFY_WITH_TIMEOUT(!plot->markerLines().isEmpty(), 15000);
        QVERIFY(finished.isEmpty());
        QVERIFY(window.cellSession().isBusy());
        QVector<snapid::widgets::MarkerLine> lines = plot->markerLines();
        QCOMPARE(int(lines.size()), 2);
        QCOMPARE(lines[0].label, QStringLiteral("assembly"));
        QCOMPARE(lines[1].label, QStringLiteral("t_span 1.5 s"));
        QCOMPARE(lines[1].t_s, lines[0].t_s + 1.5);
        // The probing phases are marked as they begin, still before the end.
        QTRY_VERIFY_WITH_TIMEOUT(plot->markerLines().size() == 4 || !finished.isEmpty(), 15000);
        QVERIFY(finished.isEmpty());
        lines = plot->markerLines();
        QCOMPARE(lines[2].label, QStringLiteral("probe_px"));
        QCOMPARE(lines[3].label, QStringLiteral("probe_nx"));

        // At the end the lines sit where the recorded phases started, once each.
        QVERIFY(finished.wait(20000));
        const auto result = finished.front().front().value<TrialRunResult>();
        QVERIFY2(result.end == TrialRunResult::End::Completed, qPrintable(result.message));
        QTest::qWait(300);
        QCOMPARE(int(plot->phaseMarkers().size()), 3);
        QCOMPARE(plot->phaseMarkers().front().t_s, plot->buffer().plotTime_s(result.trial->assemblyStart_s));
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
