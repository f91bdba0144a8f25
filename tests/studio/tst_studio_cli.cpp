// The real snapid-studio binary: --help, --version, --screenshot of the window and of one view,
// and the exit codes and messages of the failures.
#include "GuiTestBase.h"

#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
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
    }

    void helpListsEveryOption() {
        const Run run = studio({QStringLiteral("--help")}, WithoutDisplay); // a terminal without X works
        QCOMPARE(run.exitCode, 0);
        for (const char* option : {"--project", "--cell", "--urdf", "--screenshot", "--view", "--after", "--version"})
            QVERIFY2(run.out.contains(QLatin1String(option)), option);
        QVERIFY(!run.out.contains(QStringLiteral("--exit-when-ready"))); // internal, for the benchmark
    }

    void versionNamesTheProgram() {
        const Run run = studio({QStringLiteral("--version")}, WithoutDisplay);
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.startsWith(QStringLiteral("snapid-studio " SNAPID_VERSION)), qPrintable(run.out));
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
