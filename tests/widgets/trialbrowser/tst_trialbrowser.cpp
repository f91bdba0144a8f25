// SPDX-License-Identifier: Apache-2.0
// The trial browser as a user drives it: rows of a dataset, sorting, filters, selection shared
// with TrialSelection both ways, exclusion requested with the Delete key and shown greyed.
#include "TrialFixtures.h"

#include "common/StateColors.h"
#include "common/TrialSelection.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialFilterProxy.h"
#include "trialbrowser/TrialTableModel.h"

#include <QComboBox>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionHeader>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

using snapid::widgets::TrialBrowserWidget;
using snapid::widgets::TrialFilterProxy;
using snapid::widgets::TrialSelection;
using snapid::widgets::TrialTableModel;

namespace {

snapid::Dataset smallDataset() {
    using snapid::testing::labelledTrial;
    return snapid::testing::datasetOf(
        "browser test", {labelledTrial("t01", 0.0, 0.0, 1), labelledTrial("t02", 1.5, 0.0, 2),
                         labelledTrial("t03", -1.5, 0.0, 3), labelledTrial("t04", 1.5, -1.5, 7),
                         labelledTrial("t05", -2.0, 2.0, 8), labelledTrial("t10", 0.5, 0.5, 1),
                         labelledTrial("x11", 0.25, -0.25, std::nullopt)});
}

QStringList columnTexts(const QTableView* view, int column) {
    QStringList texts;
    for (int row = 0; row < view->model()->rowCount(); ++row)
        texts << view->model()->index(row, column).data().toString();
    return texts;
}

} // namespace

class TestTrialBrowser : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, _settingsDir.path());
        QCoreApplication::setOrganizationName(QStringLiteral("SnapIDTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_trialbrowser"));
    }

    // Each case starts without the column layout (sort order, widths) a previous one saved.
    void init() { QSettings().clear(); }

    void listsEveryTrialWithItsColumns() {
        const snapid::Dataset dataset = smallDataset();
        TrialBrowserWidget browser;
        browser.setDataset(&dataset);
        QCOMPARE(browser.visibleTrialCount(), 7);
        const QAbstractItemModel* model = browser.tableView()->model();
        QCOMPARE(model->columnCount(), int(TrialTableModel::ColumnCount));
        QCOMPARE(model->index(3, TrialTableModel::IdColumn).data().toString(), QStringLiteral("t04"));
        QCOMPARE(model->index(3, TrialTableModel::DxColumn).data().toString(), QStringLiteral("1.50"));
        QCOMPARE(model->index(3, TrialTableModel::DThetaZColumn).data().toString(), QStringLiteral("-1.50"));
        QCOMPARE(model->index(3, TrialTableModel::StateColumn).data().toString(), QStringLiteral("7"));
        QCOMPARE(model->index(3, TrialTableModel::OutcomeColumn).data().toString(), QStringLiteral("failure"));
        // Rows carry their state's colour (the shared palette), unlabelled ones grey.
        QCOMPARE(model->index(3, TrialTableModel::StateColumn).data(Qt::DecorationRole).value<QColor>(),
                 snapid::widgets::stateColor(7));
        QCOMPARE(model->index(6, TrialTableModel::StateColumn).data(Qt::DecorationRole).value<QColor>(),
                 snapid::widgets::stateColor(std::nullopt));
        QCOMPARE(model->index(3, 0).data(Qt::BackgroundRole).value<QBrush>().color().rgb(),
                 snapid::widgets::stateColor(7).rgb());

        browser.setDataset(nullptr);
        QCOMPARE(browser.visibleTrialCount(), 0);
    }

    void appendedTrialsAreInsertedRowsAsAFullPushShowsThem() {
        const snapid::Dataset full = smallDataset();
        TrialSelection selection;
        TrialBrowserWidget appended, pushed;
        appended.setSelection(&selection);
        pushed.setSelection(&selection);
        snapid::Dataset growing = full;
        growing.trials.resize(2);
        appended.setDataset(&growing);
        selection.select({QStringLiteral("t02"), QStringLiteral("t04")}, QStringLiteral("t02")); // t04 not shown yet
        QSignalSpy resets(appended.tableModel(), &QAbstractItemModel::modelReset);
        QSignalSpy inserted(appended.tableModel(), &QAbstractItemModel::rowsInserted);
        for (std::size_t n = 3; n <= full.trials.size(); ++n) { // one trial at a time, as a campaign records them
            growing.trials.push_back(full.trials[n - 1]);
            appended.appendTrials(growing, n - 1);
        }
        QCOMPARE(resets.count(), 0);
        QCOMPARE(inserted.count(), int(full.trials.size()) - 2);
        QCOMPARE(inserted.last().at(1).toInt(), int(full.trials.size()) - 1); // the new row at the end
        pushed.setDataset(&full);
        for (int column = 0; column < TrialTableModel::ColumnCount; ++column)
            QCOMPARE(columnTexts(appended.tableView(), column), columnTexts(pushed.tableView(), column));
        QCOMPARE(appended.visibleTrialCount(), pushed.visibleTrialCount());
        // The selection of the rows shown stays, and a trial it named before it came is selected too.
        QCOMPARE(appended.selectedTrialIds(), pushed.selectedTrialIds());
        QCOMPARE(appended.selectedTrialIds(), (QStringList{QStringLiteral("t02"), QStringLiteral("t04")}));
        QCOMPARE(appended.tableModel()->rowOf(QStringLiteral("x11")), int(full.trials.size()) - 1);
        // Rows that are not a continuation of those shown are a reset, not an append.
        appended.appendTrials(smallDataset(), 3);
        QCOMPARE(resets.count(), 1);
        QCOMPARE(appended.tableModel()->rowCount(), int(full.trials.size()));
    }

    void sortsNumbersAsNumbers() {
        const snapid::Dataset dataset = smallDataset();
        TrialBrowserWidget browser;
        browser.setDataset(&dataset);
        browser.tableView()->sortByColumn(TrialTableModel::DxColumn, Qt::AscendingOrder);
        const QStringList dx = columnTexts(browser.tableView(), TrialTableModel::DxColumn);
        QCOMPARE(dx.front(), QStringLiteral("-2.00"));
        QCOMPARE(dx.back(), QStringLiteral("1.50"));
        browser.tableView()->sortByColumn(TrialTableModel::StateColumn, Qt::DescendingOrder);
        QCOMPARE(columnTexts(browser.tableView(), TrialTableModel::StateColumn).front(), QStringLiteral("8"));
    }

    void filtersByTextAndState() {
        const snapid::Dataset dataset = smallDataset();
        TrialBrowserWidget browser;
        browser.setDataset(&dataset);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));

        QTest::keyClicks(browser.filterEdit(), QStringLiteral("t0"));
        QCOMPARE(browser.visibleTrialCount(), 5);
        browser.filterEdit()->clear();
        QTest::keyClicks(browser.filterEdit(), QStringLiteral("SUCC")); // outcome, any case
        QCOMPARE(browser.visibleTrialCount(), 2);
        browser.filterEdit()->clear();

        QComboBox* states = browser.stateFilterBox();
        states->setCurrentIndex(states->findData(7));
        QCOMPARE(browser.visibleTrialCount(), 1);
        QCOMPARE(browser.tableView()->model()->index(0, 0).data().toString(), QStringLiteral("t04"));
        states->setCurrentIndex(states->findData(TrialFilterProxy::kUnlabelled));
        QCOMPARE(browser.visibleTrialCount(), 1);
        QCOMPARE(browser.tableView()->model()->index(0, 0).data().toString(), QStringLiteral("x11"));
        // Both together: state 1 and text "10".
        states->setCurrentIndex(states->findData(1));
        QTest::keyClicks(browser.filterEdit(), QStringLiteral("10"));
        QCOMPARE(browser.visibleTrialCount(), 1);
        browser.setStateFilter(TrialFilterProxy::kAnyState);
        browser.setTextFilter({});
        QCOMPARE(browser.visibleTrialCount(), 7);
    }

    void selectionReachesTrialSelectionAndBack() {
        const snapid::Dataset dataset = smallDataset();
        TrialSelection selection;
        TrialBrowserWidget browser;
        browser.setSelection(&selection);
        browser.setDataset(&dataset);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        QSignalSpy changed(&selection, &TrialSelection::selectionChanged);

        // A click on the row of t03, then ctrl+click on t05.
        QTableView* table = browser.tableView();
        const auto clickRow = [&](int row, Qt::KeyboardModifiers modifiers) {
            const QRect rect = table->visualRect(table->model()->index(row, 0));
            QTest::mouseClick(table->viewport(), Qt::LeftButton, modifiers, rect.center());
        };
        clickRow(2, Qt::NoModifier);
        QCOMPARE(selection.selected(), QStringList{QStringLiteral("t03")});
        QCOMPARE(selection.current(), QStringLiteral("t03"));
        clickRow(4, Qt::ControlModifier);
        QCOMPARE(selection.selected(), (QStringList{QStringLiteral("t03"), QStringLiteral("t05")}));
        QCOMPARE(selection.current(), QStringLiteral("t05"));
        QCOMPARE(changed.count(), 2);

        // Another view selects: the table mirrors it, and writes nothing back (no loop).
        changed.clear();
        selection.select({QStringLiteral("t01"), QStringLiteral("x11")}, QStringLiteral("t01"));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(browser.selectedTrialIds(), (QStringList{QStringLiteral("t01"), QStringLiteral("x11")}));
        QCOMPARE(table->currentIndex().data(TrialTableModel::TrialIdRole).toString(), QStringLiteral("t01"));
        selection.clear();
        QVERIFY(browser.selectedTrialIds().isEmpty());

        // A selection made before the data arrives is shown once it does.
        selection.selectOne(QStringLiteral("t04"));
        browser.setDataset(nullptr);
        browser.setDataset(&dataset);
        QCOMPARE(browser.selectedTrialIds(), QStringList{QStringLiteral("t04")});
    }

    void deleteKeyRequestsExclusionAndExcludedRowsAreGreyed() {
        const snapid::Dataset dataset = smallDataset();
        TrialSelection selection;
        TrialBrowserWidget browser;
        browser.setSelection(&selection);
        browser.setDataset(&dataset);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        browser.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&browser));
        QSignalSpy exclude(&browser, &TrialBrowserWidget::excludeRequested);
        QSignalSpy include(&browser, &TrialBrowserWidget::includeRequested);

        selection.select({QStringLiteral("t02"), QStringLiteral("t04")});
        QVERIFY(browser.excludeAction()->isEnabled());
        QVERIFY(!browser.includeAction()->isEnabled());
        browser.tableView()->setFocus();
        QTest::keyClick(browser.tableView(), Qt::Key_Delete);
        QCOMPARE(exclude.count(), 1);
        QCOMPARE(exclude.front().front().toStringList(), (QStringList{QStringLiteral("t02"), QStringLiteral("t04")}));

        // The browser only asks; the window applies and hands the set back.
        browser.setExcludedTrials({QStringLiteral("t02"), QStringLiteral("t04")});
        const QModelIndex excludedCell = browser.tableView()->model()->index(1, 0);
        const QModelIndex includedCell = browser.tableView()->model()->index(0, 0);
        QVERIFY(excludedCell.data(TrialTableModel::ExcludedRole).toBool());
        QVERIFY(excludedCell.data(Qt::ForegroundRole).isValid());
        QVERIFY(!includedCell.data(Qt::ForegroundRole).isValid());
        QVERIFY(excludedCell.data(Qt::FontRole).value<QFont>().italic());
        QVERIFY(browser.includeAction()->isEnabled());
        QVERIFY(!browser.excludeAction()->isEnabled());
        QTest::keyClick(browser.tableView(), Qt::Key_Delete, Qt::ShiftModifier);
        QCOMPARE(include.count(), 1);
        QCOMPARE(include.front().front().toStringList().size(), 2);
    }

    void columnLayoutSurvivesARestart() {
        const snapid::Dataset dataset = smallDataset();
        {
            TrialBrowserWidget browser;
            browser.setDataset(&dataset);
            browser.tableView()->setColumnWidth(TrialTableModel::DxColumn, 123);
        }
        TrialBrowserWidget browser;
        browser.setDataset(&dataset);
        QCOMPARE(browser.tableView()->columnWidth(TrialTableModel::DxColumn), 123);
    }

    // Saved widths narrower than a header's text (another font, another language, a user's drag)
    // are restored wide enough to show it whole: no "Outco…".
    void restoredWidthsNeverCutAHeader() {
        const snapid::Dataset dataset = smallDataset();
        {
            TrialBrowserWidget browser;
            browser.setDataset(&dataset);
            for (int column = 0; column < TrialTableModel::ColumnCount; ++column) browser.tableView()->setColumnWidth(column, 1);
        }
        TrialBrowserWidget browser;
        browser.setDataset(&dataset);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        const QStringList cut = cutHeaders(browser);
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral("; "))));
    }

    void anEmptyBrowserShowsWholeHeaders() {
        // A first start: no saved widths, no rows to size the columns by (they were "dx (mm" and
        // "Outco" at 1280x800).
        TrialBrowserWidget browser;
        const snapid::Dataset empty;
        browser.setDataset(&empty);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        const QStringList cut = cutHeaders(browser);
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral("; "))));
    }

private:
    /// The headers drawn shorter than their text, as "'Outcome' needs 52 px of 40".
    static QStringList cutHeaders(TrialBrowserWidget& browser) {
        QStringList cut;
        const QHeaderView* header = browser.tableView()->horizontalHeader();
        for (int column = 0; column < TrialTableModel::ColumnCount; ++column) {
            // Any column may be the sorted one: its indicator's room counts.
            QStyleOptionHeader option;
            option.initFrom(header);
            option.rect = QRect(0, 0, header->sectionSize(column), header->height());
            option.orientation = Qt::Horizontal;
            option.sortIndicator = QStyleOptionHeader::SortDown;
            option.text = browser.tableView()->model()->headerData(column, Qt::Horizontal).toString();
            const QRect label = header->style()->subElementRect(QStyle::SE_HeaderLabel, &option, header);
            const int needed = header->fontMetrics().horizontalAdvance(option.text);
            // QHeaderView::paintSection elides the text to the label's width less 4 px.
            if (needed > label.width() - 4)
                cut << QStringLiteral("'%1' needs %2 px of %3").arg(option.text).arg(needed).arg(label.width() - 4);
        }
        return cut;
    }

    QTemporaryDir _settingsDir;
};

QTEST_MAIN(TestTrialBrowser)
#include "tst_trialbrowser.moc"
