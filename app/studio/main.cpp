// SPDX-License-Identifier: Apache-2.0
// snapid-studio: the desktop application (Qt 6 Widgets) on the shared core.
#include "LanguageSetting.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "Screenshot.h"
#include "StudioCommandLine.h"
#include "StudioTranslations.h"
#include "TerminationSignals.h"

#include "method/AllocatorTuning.h"

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();
    snapid::tuneAllocatorForTraining(); // the Studio trains models in-process

    // --help and --version answer without a display (no QApplication, no platform plugin).
    {
        QStringList early;
        for (int i = 0; i < argc; ++i) early << QString::fromLocal8Bit(argv[i]);
        if (early.contains(QStringLiteral("--help")) || early.contains(QStringLiteral("-h")) ||
            early.contains(QStringLiteral("--version"))) {
            QCoreApplication core(argc, argv);
            // The help in the language the window would use: --language CODE, else the stored choice.
            QCoreApplication::setOrganizationName(QStringLiteral("SnapID"));
            QCoreApplication::setApplicationName(QStringLiteral("SnapID Studio"));
            const qsizetype at = early.indexOf(QStringLiteral("--language"));
            QString language = at >= 0 && at + 1 < early.size() ? early[at + 1] : snapid::studio::storedLanguage();
            for (const QString& a : early)
                if (a.startsWith(QLatin1String("--language="))) language = a.mid(11);
            snapid::studio::StudioTranslations translations;
            translations.install(snapid::studio::localeForLanguage(language));
            const auto command = snapid::studio::parseStudioCommandLine(core.arguments());
            std::fputs(command.output.toLocal8Bit().constData(), command.exitCode == 0 ? stdout : stderr);
            return command.exitCode;
        }
    }

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("SnapID"));
    QApplication::setApplicationName(QStringLiteral("SnapID Studio"));
    QApplication::setApplicationVersion(QStringLiteral(SNAPID_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("org.snapid.Studio")); // installer/: icon and window grouping

    // After QApplication has taken its own arguments (-platform, -style, ...) out.
    const snapid::studio::ParsedCommandLine command = snapid::studio::parseStudioCommandLine(app.arguments());
    if (command.exitNow) {
        std::fputs(command.output.toLocal8Bit().constData(), command.exitCode == 0 ? stdout : stderr);
        return command.exitCode;
    }
    const snapid::studio::StudioOptions& options = command.options;
    // Before the window is built: its texts are set once, in the language of this run.
    snapid::studio::StudioTranslations translations;
    translations.install(snapid::studio::localeForLanguage(
        options.language.isEmpty() ? snapid::studio::storedLanguage() : options.language));
    const bool scripted = !options.screenshotFile.isEmpty() || options.exitWhenReady;

    snapid::studio::MessageLog log;
    snapid::studio::MainWindow window(options, &log);
    window.setInteractive(!scripted);
    // SIGTERM (a session logging out, systemd, kill): the arm stops and the Studio quits in order.
    snapid::studio::TerminationSignals termination;
    QObject::connect(&termination, &snapid::studio::TerminationSignals::terminationRequested, &window,
                     &snapid::studio::MainWindow::quitWithoutAsking);
    window.openStartupProject();
    if (scripted && !options.projectFolder.isEmpty() && !window.project()) {
        std::fprintf(stderr, "snapid-studio: the project %s could not be opened (see above)\n",
                     qPrintable(options.projectFolder));
        return 1;
    }

    int exitCode = 0;
    QObject::connect(&window, &snapid::studio::MainWindow::firstFrameShown, &app, [&] {
        if (options.exitWhenReady) {
            std::printf("ready after %lld ms (process start to first frame, event loop idle)\n",
                        static_cast<long long>(sinceStart.elapsed()));
            std::fflush(stdout);
            QTimer::singleShot(0, &app, [] { QApplication::exit(0); });
            return;
        }
        if (options.screenshotFile.isEmpty()) return;
        QTimer::singleShot(options.screenshotAfter_ms, &app, [&] {
            const QString error = snapid::studio::writeScreenshot(window, options.screenshotView, options.screenshotFile);
            if (!error.isEmpty()) {
                std::fprintf(stderr, "snapid-studio: %s\n", qPrintable(error));
                exitCode = 1;
            }
            QApplication::exit(exitCode);
        });
    });
    window.show();
    const int loopCode = app.exec();
    return exitCode != 0 ? exitCode : loopCode;
}
