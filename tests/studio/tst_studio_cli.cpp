// SPDX-License-Identifier: Apache-2.0
// The real snapid-studio binary: --help, --version, --screenshot of the window and of every view
// (on a project with a simulated dataset and a trained model), and the exit codes and messages of
// the failures. Also, in process: a selection in the browser moves the 3-D viewer's part.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "project/Project.h"
#include "ViewDock.h"

#include "cell/BatchSimulation.h"
#include "cell/PaperCampaigns.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialTableModel.h"

#include "partviewer/PartViewerWidget.h"

#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTableView>
#include <QtTest>

namespace {
struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};
} // namespace

class TestStudioCli : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_cli"));
        QVERIFY(_dir.isValid());
        _project = _dir.filePath(QStringLiteral("project"));
        writeProjectWithDataset(_project, QStringLiteral("CLI project"));
        // A dataset large enough to train on (every third pattern of the paper's grid) and its
        // model, active: the scatter and the tree editor then have something to draw.
        auto project = snapid::project::Project::open(_project.toStdString());
        std::vector<snapid::cell::PlannedTrial> plan;
        const auto grid = snapid::cell::paperTrainingPlan(0);
        for (std::size_t i = 0; i < grid.size(); i += 3) plan.push_back(grid[i]);
        const snapid::Dataset dataset = snapid::cell::simulatePlan(plan, "studio cli grid");
        project.saveDataset(dataset, "train");
        const snapid::Model model = snapid::trainModel(dataset, {});
        snapid::saveModel(model, project.modelFile("v1"));
        project.setActiveModel("v1");
        project.save();
    }

    void helpListsEveryOption() {
        const Run run = studio({QStringLiteral("--help")}, WithoutDisplay); // a terminal without X works
        QCOMPARE(run.exitCode, 0);
        for (const char* option : {"--project", "--cell", "--urdf", "--screenshot", "--view", "--after", "--version"})
            QVERIFY2(run.out.contains(QLatin1String(option)), option);
        QVERIFY(!run.out.contains(QStringLiteral("--exit-when-ready"))); // internal, for the benchmark
    }

    void helpInTheChosenLanguage() {
        const Run run = studio({QStringLiteral("--help"), QStringLiteral("--language"), QStringLiteral("ja")}, WithoutDisplay);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.contains(QStringLiteral("--project")), qPrintable(run.out));
        QVERIFY2(run.out.contains(QStringLiteral("プロジェクトフォルダ DIR を開きます")), qPrintable(run.out));
        QVERIFY2(run.err.isEmpty(), qPrintable(run.err)); // no "Language ja: ..." log line beside the answer
    }

    void versionNamesTheProgram() {
        const Run run = studio({QStringLiteral("--version")}, WithoutDisplay);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.startsWith(QStringLiteral("snapid-studio " SNAPID_VERSION)), qPrintable(run.out));
        QVERIFY2(run.err.isEmpty(), qPrintable(run.err));
    }

    void badArgumentsExitNonZeroWithAMessage() {
        Run run = studio({QStringLiteral("--no-such-option")});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(QStringLiteral("no-such-option")), qPrintable(run.err));
        run = studio({QStringLiteral("--view"), QStringLiteral("ftPlot")});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(QStringLiteral("--screenshot")), qPrintable(run.err));
    }

    void screenshotOfTheWindow() {
        const QString png = _dir.filePath(QStringLiteral("window.png"));
        const Run run = studio({QStringLiteral("--project"), _project, QStringLiteral("--screenshot"), png,
                                QStringLiteral("--after"), QStringLiteral("100")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QImage image(png);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() > 600 && image.height() > 400);
        QVERIFY(distinctColours(image) > 20); // a drawn window, not a blank frame
        _windowSize = image.size();
    }

    void screenshotOfOneView() {
        const QString png = _dir.filePath(QStringLiteral("browser.png"));
        const Run run = studio({QStringLiteral("--project"), _project, QStringLiteral("--screenshot"), png,
                                QStringLiteral("--view"), QStringLiteral("trialBrowser"), QStringLiteral("--after"),
                                QStringLiteral("0")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QImage image(png);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() < _windowSize.width()); // the dock, not the window
        // The browser's rows carry their state's tint: more than the window chrome's colours.
        QVERIFY(distinctColours(image) > 5);
    }

    // `--screenshot FILE --view NAME` writes each view: a drawn image, not one colour, of a dock's size.
    void screenshotOfEveryView_data() {
        QTest::addColumn<QString>("view");
        for (const char* name : {"trialBrowser", "partViewer", "ftPlot", "scoreScatter", "treeEditor", "messageLog"})
            QTest::newRow(name) << QString::fromLatin1(name);
    }
    void screenshotOfEveryView() {
        QFETCH(QString, view);
        const QString png = _dir.filePath(view + QStringLiteral(".png"));
        const Run run = studio({QStringLiteral("--project"), _project, QStringLiteral("--screenshot"), png,
                                QStringLiteral("--view"), view, QStringLiteral("--after"), QStringLiteral("300")});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QImage image(png);
        QVERIFY2(!image.isNull(), qPrintable(png));
        QVERIFY2(image.width() >= 100 && image.height() >= 80, qPrintable(QStringLiteral("%1 x %2").arg(image.width()).arg(image.height())));
        QVERIFY2(image.width() <= 4000 && image.height() <= 4000, "no larger than a screen");
        QVERIFY2(distinctColours(image) > 1, "not a single colour");
    }

    void selectionInTheBrowserMovesTheViewersPart() {
        snapid::studio::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_project));
        auto* browser = window.dock(QStringLiteral("trialBrowser"))->findChild<snapid::widgets::TrialBrowserWidget*>();
        auto* viewer =
            window.dock(QStringLiteral("partViewer"))->findChild<snapid::widgets::partviewer::PartViewerWidget*>();
        QVERIFY(browser && viewer);

        // A row whose trial has a non-zero offset, so its pose differs from the nominal one.
        QTableView* table = browser->tableView();
        int row = -1;
        QString id;
        for (int i = 0; i < table->model()->rowCount() && row < 0; ++i) {
            id = table->model()->index(i, snapid::widgets::TrialTableModel::IdColumn).data().toString();
            const auto* trial = window.dataset()->findTrial(id.toStdString());
            if (trial && trial->offset && (trial->offset->dx_mm != 0.0 || trial->offset->dtheta_z_deg != 0.0)) row = i;
        }
        QVERIFY(row >= 0);
        const auto& offset = *window.dataset()->findTrial(id.toStdString())->offset;
        QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier,
                          table->visualRect(table->model()->index(row, 0)).center());
        QCOMPARE(window.selection().current(), id);

        const auto expected =
            viewer->scene().placement().startPose({.dx_mm = offset.dx_mm, .dtheta_z_deg = offset.dtheta_z_deg});
        // The idle cell's snapshots keep arriving; the selected trial's pose must still be the one shown.
        QTRY_VERIFY_WITH_TIMEOUT(viewer->caption().contains(id), 2000);
        QTest::qWait(150); // let a few snapshot-timer ticks pass (behaviour under them is what is checked)
        QVERIFY(viewer->scene().partPose().position_mm.isApprox(expected.position_mm, 1e-9));
        QVERIFY(viewer->scene().partPose().rotation.isApprox(expected.rotation, 1e-9));
        QCOMPARE(viewer->selectedTrialId(), id);
    }

    void screenshotOfAnUnknownViewFails() {
        const QString png = _dir.filePath(QStringLiteral("none.png"));
        const Run run = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--view"),
                                QStringLiteral("noSuchView"), QStringLiteral("--after"), QStringLiteral("0")});
        QVERIFY(run.exitCode != 0);
        QVERIFY2(run.err.contains(QStringLiteral("noSuchView")) && run.err.contains(QStringLiteral("trialBrowser")),
                 qPrintable(run.err));
        QVERIFY(!QFileInfo::exists(png));
    }

    void screenshotOfABadProjectFails() {
        const QString png = _dir.filePath(QStringLiteral("bad.png"));
        const Run run = studio({QStringLiteral("--project"), _dir.filePath(QStringLiteral("missing")),
                                QStringLiteral("--screenshot"), png});
        QVERIFY(run.exitCode != 0);
        QVERIFY2(run.err.contains(QStringLiteral("project.json")), qPrintable(run.err));
        QVERIFY(!QFileInfo::exists(png));
    }

private:
    enum Display { WithDisplay, WithoutDisplay };

    Run studio(const QStringList& arguments, Display display = WithDisplay) {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        if (display == WithoutDisplay) {
            env.remove(QStringLiteral("DISPLAY"));
            env.remove(QStringLiteral("WAYLAND_DISPLAY"));
            env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        }
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), _dir.filePath(QStringLiteral("config"))); // no user settings
        process.setProcessEnvironment(env);
        process.start(QStringLiteral(SNAPID_STUDIO), arguments);
        Run run;
        if (!process.waitForFinished(30000)) {
            process.kill();
            process.waitForFinished();
            run.err = QStringLiteral("timed out");
            return run;
        }
        run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
        run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
        run.err = QString::fromLocal8Bit(process.readAllStandardError());
        return run;
    }

    static int distinctColours(const QImage& image) {
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 4)
            for (int x = 0; x < image.width(); x += 4) colours.insert(image.pixel(x, y));
        return colours.size();
    }

    QTemporaryDir _dir;
    QString _project;
    QSize _windowSize;
};

QTEST_MAIN(TestStudioCli)
#include "tst_studio_cli.moc"
