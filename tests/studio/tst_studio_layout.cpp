// SPDX-License-Identifier: Apache-2.0
// The window's layout on the screen it gets (run at 1600x1000 and 1280x800, see CMakeLists.txt):
// every dock open at once, a restored geometry larger than the screen, and Reset Layout. The
// window must stay within the screen and no visible dock may overlap another, also with the Run dock
// open, a run identified and simulated. With a trained
// model, in English and Japanese, the views' combos, the trial table's headers, the F/T plot's
// strip titles and the scores' title line show their texts whole; the tree editor's drawing at
// Fit is legible and every node can be reached, and its candidate table fits the inspector.
#include "GuiTestBase.h"
#include "TrainedGridProject.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "StudioTranslations.h"
#include "ViewDock.h"
#include "ftplot/FtPlotWidget.h"
#include "scorescatter/ScoreScatterWidget.h"
#include "treeeditor/TreeCanvas.h"
#include "treeeditor/TreeEditorWidget.h"
#include "treeeditor/TreeNodeInspector.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "workflows/run/RunPanel.h"

#include "method/AllocatorTuning.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFontInfo>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMainWindow>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSplitter>
#include <QStatusBar>
#include <QStyleOptionComboBox>
#include <QStyleOptionHeader>
#include <QTableView>
#include <QTableWidget>
#include <QToolBar>
#include <QtTest>

#include <memory>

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

/// Empty when every item of `box` fits the box's text field as the style paints it; else the cut
/// items.
QString cutComboItems(const QComboBox& box) {
    QStyleOptionComboBox option;
    option.initFrom(&box);
    option.editable = box.isEditable();
    option.frame = box.hasFrame();
    // The label is drawn in the edit field less a pixel each side (QCommonStyle, CE_ComboBoxLabel).
    const QRect field = box.style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, &box);
    const QFontMetrics metrics(box.font());
    QStringList cut;
    for (int i = 0; i < box.count(); ++i) {
        const int icon = box.itemIcon(i).isNull() ? 0 : box.iconSize().width() + 4;
        const int needed = metrics.horizontalAdvance(box.itemText(i)) + icon;
        if (needed > field.width() - 2)
            cut << QStringLiteral("'%1' needs %2 px of %3").arg(box.itemText(i)).arg(needed).arg(field.width() - 2);
    }
    if (box.count() == 0) cut << QStringLiteral("no items");
    return cut.join(QStringLiteral("; "));
}

/// Empty when every column header of `table` shows its text whole and inside the view (no
/// horizontal scrolling); else the cut ones.
QString cutHeaders(const QTableView& table) {
    const QHeaderView* header = table.horizontalHeader();
    QStringList cut;
    for (int i = 0; i < header->count(); ++i) {
        if (header->isSectionHidden(i)) continue;
        QStyleOptionHeader option;
        option.initFrom(header);
        option.rect = QRect(0, 0, header->sectionSize(i), header->height());
        option.section = i;
        option.orientation = Qt::Horizontal;
        option.text = table.model()->headerData(i, Qt::Horizontal).toString();
        if (header->isSortIndicatorShown() && header->sortIndicatorSection() == i)
            option.sortIndicator = header->sortIndicatorOrder() == Qt::AscendingOrder ? QStyleOptionHeader::SortDown
                                                                                      : QStyleOptionHeader::SortUp;
        // QHeaderView::paintSection elides the text to the label's rectangle less 4 px.
        const QRect label = header->style()->subElementRect(QStyle::SE_HeaderLabel, &option, header);
        const int needed = QFontMetrics(header->font()).horizontalAdvance(option.text);
        const int left = header->sectionViewportPosition(i);
        if (needed > label.width() - 4)
            cut << QStringLiteral("'%1' needs %2 px of %3").arg(option.text).arg(needed).arg(label.width() - 4);
        if (left < 0 || left + header->sectionSize(i) > header->viewport()->width())
            cut << QStringLiteral("'%1' (%2..%3 px) leaves the view (%4 px)")
                       .arg(option.text)
                       .arg(left)
                       .arg(left + header->sectionSize(i))
                       .arg(header->viewport()->width());
    }
    return cut.join(QStringLiteral("; "));
}

/// Empty when each strip's y title of `plot` is drawn whole (drawAxes cuts it to the strip's height).
QString cutPlotTitles(const snapid::widgets::FtPlotWidget& plot) {
    QStringList cut;
    const QFontMetricsF metrics(plot.font());
    for (int p = 0; p < plot.panelCount(); ++p) {
        const QString title = plot.panelAxisTitle(p);
        const double room = plot.panelMapping(p).pixels().height();
        if (title.isEmpty() || metrics.horizontalAdvance(title) > room)
            cut << QStringLiteral("'%1' needs %2 px of %3").arg(title).arg(metrics.horizontalAdvance(title)).arg(room);
    }
    return cut.join(QStringLiteral("; "));
}

void settle() {
    QTest::qWait(300); // the layout and the geometry clamp run from queued events
}

} // namespace

class TestStudioLayout : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _folder;
    QString _project; ///< the paper's 9 x 9 grid once and a model trained on it

    /// The window built in `language` (installed into `translations`, which must outlive it) and
    /// shown with the trained project open; null when any of it fails.
    std::unique_ptr<MainWindow> windowWithTrainedProject(snapid::studio::StudioTranslations& translations,
                                                         const QString& language) {
        if (language != QLatin1String("en") && translations.install(QLocale(language)).isEmpty()) return nullptr;
        auto window = std::make_unique<MainWindow>();
        window->show();
        if (!QTest::qWaitForWindowExposed(window.get()) || !window->openProject(_project) || !window->model()) return nullptr;
        return window;
    }

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_layout"));
        snapid::tuneAllocatorForTraining();
        QVERIFY(_folder.isValid());
        _project = _folder.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(_project.toStdString(), "layout test");
    }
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

    void textsOfTheViewsAreWholeWithAModel_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("ja") << QStringLiteral("ja");
    }

    // The default layout with a trained model: the tree editor's Phase combo ("assembl" once its
    // items arrived), the node inspector's state combo ("state 2 (no…"), the trial table's headers
    // ("Outco…") and the F/T plot's strip titles.
    void textsOfTheViewsAreWholeWithAModel() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        const std::unique_ptr<MainWindow> shown = windowWithTrainedProject(translations, language);
        QVERIFY(shown);
        MainWindow& window = *shown;
        settle();
        QVERIFY2(layoutProblems(window).isEmpty(), qPrintable(layoutProblems(window)));

        auto* editor = window.dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor);
        auto* phaseBox = editor->findChild<QToolBar*>() ? editor->findChild<QToolBar*>()->findChild<QComboBox*>() : nullptr;
        QVERIFY(phaseBox);
        QVERIFY(phaseBox->count() >= 1);
        QVERIFY2(cutComboItems(*phaseBox).isEmpty(), qPrintable(QStringLiteral("phase: ") + cutComboItems(*phaseBox)));

        editor->selectNode(snapid::Phase::Assembly, 0); // the root: states to move on its larger side
        settle();
        auto* moveState = editor->findChild<snapid::widgets::TreeNodeInspector*>()->findChild<QComboBox*>(
            QStringLiteral("moveStateBox"));
        QVERIFY(moveState);
        QVERIFY(moveState->isVisible());
        QVERIFY(moveState->count() >= 1);
        QVERIFY2(cutComboItems(*moveState).isEmpty(), qPrintable(QStringLiteral("inspector: ") + cutComboItems(*moveState)));

        auto* table = window.dock(QStringLiteral("trialBrowser"))->findChild<QTableView*>(QStringLiteral("trialTable"));
        QVERIFY(table);
        QVERIFY(table->model()->rowCount() > 0);
        QVERIFY2(cutHeaders(*table).isEmpty(), qPrintable(QStringLiteral("trial table: ") + cutHeaders(*table)));

        auto* plot = window.dock(QStringLiteral("ftPlot"))->findChild<snapid::widgets::FtPlotWidget*>();
        QVERIFY(plot);
        QVERIFY(plot->panelCount() >= 1);
        QVERIFY2(cutPlotTitles(*plot).isEmpty(), qPrintable(QStringLiteral("F/T plot: ") + cutPlotTitles(*plot)));

        // The scores' title line: the root's compact title at least ("Fz: {1} vs {2, 3, 4, 5, 6,…" once).
        auto* scatter = window.dock(QStringLiteral("scoreScatter"))->findChild<snapid::widgets::ScoreScatterWidget*>();
        QVERIFY(scatter);
        QTRY_VERIFY_WITH_TIMEOUT(!scatter->isComputing(), 15000);
        QVERIFY2(!scatter->shownTitle().contains(QChar(0x2026)), qPrintable(scatter->shownTitle()));
    }

    void treeEditorAtFitIsLegibleAndWhole_data() { textsOfTheViewsAreWholeWithAModel_data(); }

    // The default layout with the trained 9-state grid model and Fit on: the node text is drawn at
    // 8 px or more (Fit scrolls rather than shrinking the tree further), every node's box lies on
    // the canvas that the scroll bars reach, and the inspector's candidate table needs no
    // sideways scrolling, its headers whole and every cut cell's text in its tooltip.
    void treeEditorAtFitIsLegibleAndWhole() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        const std::unique_ptr<MainWindow> shown = windowWithTrainedProject(translations, language);
        QVERIFY(shown);
        MainWindow& window = *shown;
        auto* dock = window.dock(QStringLiteral("treeEditor"));
        auto* editor = dock->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor);
        editor->selectNode(snapid::Phase::Assembly, 0);
        settle();
        const QSize screen = window.screen()->availableGeometry().size();
        if (const QString dir = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR"); !dir.isEmpty()) {
            const QString stem = QStringLiteral("%1/treeeditor-%2x%3-%4").arg(dir).arg(screen.width()).arg(screen.height()).arg(language);
            window.grab().save(stem + QStringLiteral("-window.png"));
            dock->grab().save(stem + QStringLiteral("-dock.png"));
        }

        snapid::widgets::TreeCanvas* canvas = editor->canvas();
        QVERIFY(canvas->fitToView());
        QVERIFY(canvas->layout().nodes.size() >= 17); // 9 leaves, 8 splits
        const double textPx = canvas->scale() * QFontInfo(canvas->font()).pixelSize();
        QVERIFY2(textPx >= 8.0, qPrintable(QStringLiteral("node text %1 px at scale %2").arg(textPx).arg(canvas->scale())));
        auto* scroll = editor->findChild<QScrollArea*>(QStringLiteral("treeScroll"));
        QVERIFY(scroll && scroll->widget() == canvas);
        // The scroll bars reach the whole canvas: its size less the viewport's.
        QCOMPARE(scroll->horizontalScrollBar()->maximum(), std::max(0, canvas->width() - scroll->viewport()->width()));
        QCOMPARE(scroll->verticalScrollBar()->maximum(), std::max(0, canvas->height() - scroll->viewport()->height()));
        for (const auto& n : canvas->layout().nodes)
            QVERIFY2(canvas->rect().contains(canvas->nodeRect(n.id)),
                     qPrintable(QStringLiteral("node #%1 at %2,%3 %4x%5 leaves the canvas %6x%7")
                                    .arg(n.id).arg(canvas->nodeRect(n.id).x()).arg(canvas->nodeRect(n.id).y())
                                    .arg(canvas->nodeRect(n.id).width()).arg(canvas->nodeRect(n.id).height())
                                    .arg(canvas->width()).arg(canvas->height())));

        auto* table = editor->findChild<snapid::widgets::TreeNodeInspector*>()->findChild<QTableWidget*>();
        QVERIFY(table && table->isVisible());
        QVERIFY(table->rowCount() >= 1);
        QVERIFY2(table->horizontalScrollBar()->maximum() == 0,
                 qPrintable(QStringLiteral("the candidate table scrolls %1 px sideways in %2 px")
                                .arg(table->horizontalScrollBar()->maximum()).arg(table->viewport()->width())));
        QVERIFY2(cutHeaders(*table).isEmpty(), qPrintable(QStringLiteral("candidates: ") + cutHeaders(*table)));
        for (int row = 0; row < table->rowCount(); ++row)
            for (int col = 0; col < table->columnCount(); ++col) {
                const QTableWidgetItem* item = table->item(row, col);
                QFont font = item->font();
                const int needed = QFontMetrics(font).horizontalAdvance(item->text()) + 8; // the cell's margins
                if (needed > table->columnWidth(col))
                    QVERIFY2(item->toolTip().contains(item->text()),
                             qPrintable(QStringLiteral("row %1 column %2 '%3' is cut without a tooltip").arg(row).arg(col).arg(item->text())));
            }
    }

    // Issue 16: the project opened before the window shows (as `snapid-studio --project` does),
    // the tree editor opens at the top of the tree with the selected root wholly in view; before
    // the fix only the root's bottom line showed.
    void treeEditorOpensWithTheSelectedRootInView() {
        MainWindow window;
        QVERIFY(window.openProject(_project) && window.model());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        settle();
        auto* editor = window.dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor);
        snapid::widgets::TreeCanvas* canvas = editor->canvas();
        auto* scroll = editor->findChild<QScrollArea*>(QStringLiteral("treeScroll"));
        QVERIFY(scroll && canvas->selectedNode() == 0);
        const QRect root = canvas->nodeRect(0).translated(canvas->pos());
        QVERIFY2(scroll->viewport()->rect().contains(root.adjusted(-4, -4, 4, 4)),
                 qPrintable(QStringLiteral("root at %1,%2 %3x%4 in a viewport %5x%6").arg(root.x()).arg(root.y())
                                .arg(root.width()).arg(root.height()).arg(scroll->viewport()->width()).arg(scroll->viewport()->height())));
        QCOMPARE(scroll->verticalScrollBar()->value(), 0);
    }

    // Issue 16 at 1280x800: the tree editor showed about two nodes, the root's children cut at the
    // canvas's edges, and the tree's title, drawn on the canvas, lost its left end when the canvas
    // scrolled to the root. Now the root and both its children are wholly in the view at legible
    // text, beside the whole inspector, the 3-D view, the F/T plot and the scores still shown; the
    // title above the view shows whole (wrapped when narrow).
    void treeEditorShowsTheRootAndItsChildrenBesideTheViews() {
        snapid::studio::StudioTranslations translations;
        const std::unique_ptr<MainWindow> shown = windowWithTrainedProject(translations, QStringLiteral("en"));
        QVERIFY(shown);
        MainWindow& window = *shown;
        settle();
        QVERIFY2(layoutProblems(window).isEmpty(), qPrintable(layoutProblems(window)));
        auto* editor = window.dock(QStringLiteral("treeEditor"))->findChild<snapid::widgets::TreeEditorWidget*>();
        QVERIFY(editor);
        snapid::widgets::TreeCanvas* canvas = editor->canvas();
        auto* scroll = editor->findChild<QScrollArea*>(QStringLiteral("treeScroll"));
        QVERIFY(scroll && canvas->selectedNode() == 0 && canvas->fitToView());
        const double textPx = canvas->scale() * QFontInfo(canvas->font()).pixelSize();
        QVERIFY2(textPx >= 8.0, qPrintable(QStringLiteral("node text %1 px").arg(textPx)));
        const snapid::Tree& tree = window.model()->phase(snapid::Phase::Assembly)->tree;
        QVERIFY(!tree.node(0).isLeaf());
        for (const int id : {0, tree.node(0).positiveChild, tree.node(0).negativeChild}) {
            const QRect box = canvas->nodeRect(id).translated(canvas->pos());
            QVERIFY2(scroll->viewport()->rect().contains(box),
                     qPrintable(QStringLiteral("node #%1 at %2,%3 %4x%5 in a view %6x%7").arg(id).arg(box.x()).arg(box.y())
                                    .arg(box.width()).arg(box.height()).arg(scroll->viewport()->width())
                                    .arg(scroll->viewport()->height())));
        }
        auto* inspector = editor->findChild<snapid::widgets::TreeNodeInspector*>();
        QVERIFY(inspector && inspector->isVisible());
        QVERIFY2(inspector->width() >= inspector->minimumSizeHint().width(), qPrintable(QString::number(inspector->width())));
        // The views the tree editor must not push away, each of a usable size.
        for (const char* name : {"partViewer", "ftPlot", "scoreScatter"}) {
            const QDockWidget* view = window.dock(QLatin1String(name));
            QVERIFY2(view && view->isVisible() && !view->visibleRegion().isEmpty() && view->width() >= 200 &&
                         view->height() >= 180,
                     qPrintable(QStringLiteral("%1: %2x%3").arg(QLatin1String(name)).arg(view->width()).arg(view->height())));
        }
        // The title: above the view, whole, never scrolled.
        auto* title = editor->findChild<QLabel*>(QStringLiteral("treeTitleLabel"));
        QVERIFY2(title, "no title above the tree's view");
        QVERIFY(title->isVisible() && title->text() == canvas->title() && title->text().contains(QStringLiteral("17 nodes")));
        QVERIFY(!scroll->isAncestorOf(title));
        QVERIFY2(title->wordWrap() ? title->heightForWidth(title->contentsRect().width()) <= title->contentsRect().height()
                                   : title->fontMetrics().horizontalAdvance(title->text()) <= title->contentsRect().width(),
                 qPrintable(QStringLiteral("title cut in %1x%2").arg(title->width()).arg(title->height())));
        QVERIFY(title->visibleRegion().boundingRect() == title->rect());
    }

    void theRunDockWithARunAndASimulationFitsTheScreen() {
        // The case: the Run dock opened with a model, a run identified and simulated grew
        // the window past the screen and drew the run list over the 3-D view and the F/T plot.
        snapid::studio::StudioTranslations translations;
        const std::unique_ptr<MainWindow> window = windowWithTrainedProject(translations, QStringLiteral("en"));
        QVERIFY(window);
        settle();
        const QSize before = window->frameGeometry().size();
        window->findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger();
        settle();
        auto* panel = window->findChild<snapid::studio::run::RunPanel*>();
        QVERIFY(panel && panel->isVisible());
        QVERIFY2(layoutProblems(*window).isEmpty(), qPrintable(QStringLiteral("opened: ") + layoutProblems(*window)));
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QTRY_VERIFY_WITH_TIMEOUT(run->isEnabled() && !window->cellSession().isBusy(), 10000);
        QSignalSpy identified(panel, &snapid::studio::run::RunPanel::runIdentified);
        run->click();
        QVERIFY(identified.wait(60000));
        settle();
        QVERIFY2(layoutProblems(*window).isEmpty(), qPrintable(QStringLiteral("identified: ") + layoutProblems(*window)));
        QSignalSpy ended(panel, &snapid::studio::run::RunPanel::runEnded);
        panel->findChild<QPushButton*>(QStringLiteral("simulateButton"))->click();
        QVERIFY(ended.wait(60000));
        settle();
        QVERIFY2(layoutProblems(*window).isEmpty(), qPrintable(QStringLiteral("simulated: ") + layoutProblems(*window)));
        QCOMPARE(window->frameGeometry().size(), before); // no dock grew the window
        // Issue 16 at 1600x1000: the Runs list was below the fold of the Run dock (it scrolled).
        // Now it shows whole, without scrolling the dock, with room for a few runs, and the live
        // views stay in sight.
        auto* runs = panel->findChild<QListWidget*>(QStringLiteral("runsList"));
        QVERIFY(runs && runs->count() >= 1);
        if (const QString dir = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR"); !dir.isEmpty()) {
            const QSize screen = window->screen()->availableGeometry().size();
            window->grab().save(QStringLiteral("%1/run-dock-%2x%3.png").arg(dir).arg(screen.width()).arg(screen.height()));
        }
        const QRect shownPart = runs->visibleRegion().boundingRect();
        QVERIFY2(runs->isVisible() && shownPart == runs->rect() && runs->height() >= 3 * runs->fontMetrics().height(),
                 qPrintable(QStringLiteral("the runs list (%1 px high) shows %2 px")
                                .arg(runs->height()).arg(shownPart.height())));
        const auto* steps = panel->findChild<QListWidget*>(QStringLiteral("runStepsList"));
        QVERIFY(steps && !steps->geometry().intersects(runs->geometry()));
        for (const char* name : {"partViewer", "ftPlot"})
            QVERIFY2(!window->dock(QLatin1String(name))->visibleRegion().isEmpty(), name);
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
