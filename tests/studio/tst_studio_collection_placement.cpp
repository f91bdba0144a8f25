// SPDX-License-Identifier: Apache-2.0
// Where the collection wizard opens (run at 1600x1000 and 1280x800, see collection.cmake): beside
// the live views (the 3-D viewer and the F/T plot), never over them, within the screen and no
// smaller than its contents need, on the Plan page and on the Run page while a trial is collected,
// in English and Japanese. SNAPID_SCREENSHOT_DIR set: the screen with the wizard is saved there.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "StudioTranslations.h"
#include "ViewDock.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/WorkflowContext.h"
#include "workflows/collection/WizardPlacement.h"

#include <QCheckBox>
#include <QGuiApplication>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QScreen>
#include <QtTest>

#include <algorithm>
#include <cstdlib>

using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::test::placementProblems;
using snapid::test::rectText;

namespace {

void screenshotOfTheScreen(const QString& name) {
    const QString folder = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
    if (folder.isEmpty()) return;
    QTest::qWait(300); // the views repaint
    QGuiApplication::primaryScreen()->grabWindow(0).save(folder + QLatin1Char('/') + name);
}

} // namespace

class TestStudioCollectionPlacement : public snapid::test::GuiTestBase {
    Q_OBJECT
    QTemporaryDir _dir;

private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_collection_placement"));
        QVERIFY(_dir.isValid());
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    // The geometry alone: the largest free region wins, never one that meets the live views.
    void placementBesideAvoidsTheLiveRegion() {
        const QRect screen(0, 0, 1600, 1000), window(80, 50, 1440, 900), live(430, 110, 1090, 420);
        const auto below = snapid::studio::placementBeside(live, window, screen, {700, 400}, {960, 620});
        QVERIFY(below);
        QVERIFY(!below->intersects(live));
        QVERIFY(screen.contains(*below));
        QCOMPARE(below->size(), QSize(960, 466)); // as tall as the region below (534..999) allows
        QVERIFY(std::abs(below->center().x() - live.center().x()) <= 1); // centred under them
        // Too tall for below and too wide for beside: no place.
        QVERIFY(!snapid::studio::placementBeside(live, window, screen, {700, 600}, {960, 620}));
        // Narrow and tall fits left of the live views.
        const auto left = snapid::studio::placementBeside(live, window, screen, {380, 600}, {400, 900});
        QVERIFY(left && left->right() < live.left() && screen.contains(*left));
    }

    // Where no region beside them has room, the live views' row gives up height (the views under
    // them take it) and gets it back.
    void theLiveViewsGiveUpHeightAndGetItBack() {
        auto window = snapid::test::openCollectionWindow(snapid::test::makeCollectionProject(_dir, QStringLiteral("height")));
        QVERIFY(window);
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QTest::qWait(200);
        auto* views = dynamic_cast<snapid::studio::WorkflowViews*>(window->findChild<snapid::studio::WorkflowContext*>());
        QVERIFY(views);
        const QRect before = views->liveViewsGeometry();
        QVERIFY(before.isValid());
        // As far as the views' minimum heights allow (at 1280x800 they are there already).
        int floor = 0;
        for (const char* name : {"partViewer", "ftPlot"})
            floor = std::max(floor, window->dock(QLatin1String(name))->minimumSizeHint().height());
        const int expected = std::max(before.height() - 60, floor);
        QVERIFY(views->changeLiveViewsHeight(-60));
        QTRY_VERIFY2(std::abs(views->liveViewsGeometry().height() - expected) <= 2,
                     qPrintable(rectText(views->liveViewsGeometry()) + QStringLiteral(" from ") + rectText(before) +
                                QStringLiteral(", expected %1 px tall").arg(expected)));
        QCOMPARE(views->liveViewsGeometry().top(), before.top());
        QVERIFY(views->changeLiveViewsHeight(before.height() - expected));
        QTRY_VERIFY(std::abs(views->liveViewsGeometry().height() - before.height()) <= 2);
    }

    void theWizardLeavesTheLiveViewsInSight_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("ja") << QStringLiteral("ja");
    }

    void theWizardLeavesTheLiveViewsInSight() {
        QFETCH(QString, language);
        snapid::studio::StudioTranslations translations;
        if (language != QLatin1String("en")) QVERIFY(!translations.install(QLocale(language)).isEmpty());
        auto window = snapid::test::openCollectionWindow(snapid::test::makeCollectionProject(_dir, language));
        QVERIFY(window);
        QVERIFY(QTest::qWaitForWindowExposed(window.get()));
        QTest::qWait(200); // the default layout's sizes
        snapid::studio::ViewDock* viewer = window->dock(QStringLiteral("partViewer"));
        const int viewerHeight = viewer->height();
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        QVERIFY2(placementProblems(*window, *wizard).isEmpty(), qPrintable(QStringLiteral("plan page: ") + placementProblems(*window, *wizard)));

        snapid::test::setLinePlan(*wizard, "line", 1.0);
        // The cell check as passCellCheck() does it, without reading its (translated) texts.
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));
        QTest::mouseClick(snapid::test::child<QPushButton>(wizard, "zeroSensorButton"), Qt::LeftButton);
        snapid::test::child<QCheckBox>(wizard, "startPoseConfirmed")->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(wizard->button(QWizard::CommitButton)->isEnabled(), 10000);
        wizard->next();
        auto* run = snapid::test::child<CollectionRunPage>(wizard, "collectionRunPage");
        QCOMPARE(wizard->currentId(), int(CollectionWizard::RunPageId));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == CollectionRunPage::State::WaitingForOutcome, 15000);
        QVERIFY2(placementProblems(*window, *wizard).isEmpty(), qPrintable(QStringLiteral("run page: ") + placementProblems(*window, *wizard)));
        const QSize screen = window->screen()->size();
        screenshotOfTheScreen(QStringLiteral("studio-collection-screen-%1x%2-%3%4.png")
                                  .arg(screen.width())
                                  .arg(screen.height())
                                  .arg(language, QString()));

        // Closed (stopped, to resume later): the live views get back any height they gave up.
        dialogs().setAnswer(QMessageBox::Yes);
        QPointer<CollectionWizard> closing(wizard);
        wizard->reject();
        QTRY_VERIFY_WITH_TIMEOUT(!closing, 10000);
        QTRY_VERIFY2(std::abs(viewer->height() - viewerHeight) <= 2,
                     qPrintable(QStringLiteral("%1 px, was %2").arg(viewer->height()).arg(viewerHeight)));
    }
};

QTEST_MAIN(TestStudioCollectionPlacement)
#include "tst_studio_collection_placement.moc"
