// SPDX-License-Identifier: Apache-2.0
// The Run dock's list of runs shows every line whole (run at 1600x1000 and 1280x800, see
// run.cmake), in English and Japanese: wrapped at the list's width, never elided or cut, and
// each line's full text as its tooltip. The runs are an earlier session's, from the project's logs.
// SNAPID_SCREENSHOT_DIR set: the window with the list is saved there.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "StudioTranslations.h"
#include "workflows/run/RunPanel.h"
#include "workflows/run/RunRecord.h"

#include "cell/RecoveryRunSettings.h"
#include "method/RecoveryPlanner.h"
#include "project/Project.h"

#include <QAction>
#include <QDockWidget>
#include <QListWidget>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStyle>
#include <QStyleOptionViewItem>
#include <QtTest>

using snapid::studio::MainWindow;
using snapid::studio::run::RunPanel;
using snapid::studio::run::RunRecord;
using snapid::studio::run::RunStatus;

namespace {

/// Runs of every kind the list words differently: seated and added, not seated, stopped, failed.
void writeEarlierRuns(const std::filesystem::path& project) {
    RunRecord seated;
    seated.id = QStringLiteral("r0001");
    seated.started = QStringLiteral("2026-03-01T10:00:00Z");
    seated.cell = QStringLiteral("virtual");
    seated.modelVersion = QStringLiteral("v0001");
    seated.offset = {.dx_mm = -1.75, .dtheta_z_deg = -1.25};
    seated.status = RunStatus::Simulated;
    snapid::cell::IdentifiedInsertion insertion;
    insertion.decision.state = 9;
    insertion.decision.assemblyState = 9;
    insertion.decision.probability = 0.81;
    seated.insertion = insertion;
    seated.plan = snapid::planRecovery(9, 3.0, snapid::cell::RecoveryRunSettings{}.recovery);
    snapid::cell::RecoveryRun done;
    done.seated = true;
    seated.simulation = done;
    seated.addedAsTrial = QStringLiteral("run_r0001");
    snapid::studio::run::writeRunLog(project, seated);

    RunRecord notSeated = seated;
    notSeated.id = QStringLiteral("r0002");
    notSeated.started = QStringLiteral("2026-03-01T10:05:00Z");
    notSeated.status = RunStatus::Executed;
    notSeated.simulation.reset();
    done.seated = false;
    notSeated.execution = done;
    notSeated.addedAsTrial.clear();
    snapid::studio::run::writeRunLog(project, notSeated);

    RunRecord stopped;
    stopped.id = QStringLiteral("r0003");
    stopped.started = QStringLiteral("2026-03-02T09:30:00Z");
    stopped.offset = {.dx_mm = 2.5, .dtheta_z_deg = 0.5};
    stopped.status = RunStatus::Stopped;
    stopped.message = QStringLiteral("stopped by the user");
    snapid::studio::run::writeRunLog(project, stopped);

    RunRecord failed = stopped;
    failed.id = QStringLiteral("r0004");
    failed.status = RunStatus::Failed;
    failed.message = QStringLiteral("the cell did not answer");
    snapid::studio::run::writeRunLog(project, failed);
}

/// Empty when the item's text fits its row as the list's style lays it out (wrapped at the row's
/// width); else what is cut.
QString cutLine(const QListWidget& list, const QListWidgetItem& item) {
    const QRect rect = list.visualItemRect(&item);
    QStringList problems;
    if (rect.left() < 0 || rect.right() >= list.viewport()->width() || rect.width() < list.viewport()->width() * 9 / 10)
        problems << QStringLiteral("the row (%1..%2 px) leaves the list (%3 px)").arg(rect.left()).arg(rect.right()).arg(list.viewport()->width());
    // The style's own measure of the text at this row's width (what painting the row uses).
    QStyleOptionViewItem option;
    option.initFrom(&list);
    option.rect = rect;
    option.text = item.text();
    option.font = list.font();
    option.fontMetrics = QFontMetrics(option.font);
    option.features = QStyleOptionViewItem::HasDisplay;
    if (list.wordWrap()) option.features |= QStyleOptionViewItem::WrapText;
    option.textElideMode = Qt::ElideNone;
    option.decorationPosition = QStyleOptionViewItem::Left;
    const QSize needed = list.style()->sizeFromContents(QStyle::CT_ItemViewItem, &option, QSize(), &list);
    if (needed.height() > rect.height())
        problems << QStringLiteral("needs %1 px of height, has %2").arg(needed.height()).arg(rect.height());
    if (needed.width() > rect.width()) problems << QStringLiteral("needs %1 px of width, has %2").arg(needed.width()).arg(rect.width());
    if (item.toolTip() != item.text()) problems << QStringLiteral("the tooltip is not the line");
    return problems.isEmpty() ? QString() : item.text().replace(QLatin1Char('\n'), QLatin1Char(' ')) + QStringLiteral(": ") + problems.join(QStringLiteral(", "));
}

} // namespace

class TestStudioRunList : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _project;

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_run_list"));
        QVERIFY(_dir.isValid());
        _project = _dir.filePath(QStringLiteral("runs"));
        snapid::project::Project::create(_project.toStdString(), "earlier runs");
        writeEarlierRuns(_project.toStdString());
    }

    void init() { QSettings().clear(); }

    void everyLineOfTheRunsListIsWhole_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("ja") << QStringLiteral("ja");
    }

    void everyLineOfTheRunsListIsWhole() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        if (language != QLatin1String("en")) QVERIFY(!translations.install(QLocale(language)).isEmpty());
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* panel = window.findChild<RunPanel*>();
        QVERIFY(panel);
        QSignalSpy loaded(panel, &RunPanel::earlierRunsLoaded);
        QVERIFY(window.openProject(_project));
        QVERIFY(loaded.wait(5000));
        window.findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger(); // the Run dock, in front
        auto* runs = panel->findChild<QListWidget*>(QStringLiteral("runsList"));
        QVERIFY(runs);
        QTRY_VERIFY(runs->isVisible());
        // The dock scrolls when it is shorter than the panel: the list brought into view.
        auto* scroll = window.findChild<QDockWidget*>(QStringLiteral("runPanel"))->findChild<QScrollArea*>();
        if (scroll) scroll->ensureWidgetVisible(runs);
        QTRY_VERIFY(!runs->visibleRegion().isEmpty());
        QCOMPARE(runs->count(), 4);
        QTest::qWait(300); // the rows are laid out again 100 ms after the list's last resize
        QCOMPARE(runs->horizontalScrollBar()->maximum(), 0);
        QStringList cut;
        for (int row = 0; row < runs->count(); ++row)
            if (const QString problem = cutLine(*runs, *runs->item(row)); !problem.isEmpty()) cut << problem;
        QVERIFY2(cut.isEmpty(), qPrintable(QStringLiteral("list %1 px wide: ").arg(runs->viewport()->width()) + cut.join(QStringLiteral(" | "))));
        if (const QString dir = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR"); !dir.isEmpty())
            window.grab().save(QStringLiteral("%1/studio-run-list-%2x%3-%4.png")
                                   .arg(dir)
                                   .arg(window.screen()->size().width())
                                   .arg(window.screen()->size().height())
                                   .arg(language));
        // The newest first; the seated run says it is in the dataset.
        QVERIFY(runs->item(0)->text().startsWith(QStringLiteral("r0004")));
        QVERIFY(runs->item(3)->text().startsWith(QStringLiteral("r0001")));
        // A stopped or failed run says so once ("stopped", not "stopped (stopped)").
        for (int row : {0, 1}) QCOMPARE(runs->item(row)->text().count(QLatin1Char('(')), 0);
    }
};

QTEST_MAIN(TestStudioRunList)
#include "tst_studio_run_list.moc"
