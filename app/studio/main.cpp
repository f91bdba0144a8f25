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
#include <QLoggingCategory>
#include <QTextStream>
#include <QTimer>

#include <cstdio>

namespace {

QStringList rawArguments(int argc, char** argv) {
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    return arguments;
}

bool asksForHelpOrVersion(const QStringList& arguments) {
    return arguments.contains(QStringLiteral("--help")) || arguments.contains(QStringLiteral("-h")) ||
           arguments.contains(QStringLiteral("--version"));
}

/// The language the window would use: --language CODE, else the stored choice.
QString languageForHelp(const QStringList& arguments) {
    const qsizetype at = arguments.indexOf(QStringLiteral("--language"));
    QString language = at >= 0 && at + 1 < arguments.size() ? arguments[at + 1] : snapid::studio::storedLanguage();
    for (const QString& a : arguments)
        if (a.startsWith(QLatin1String("--language="))) language = a.mid(11);
    return language;
}

int printOutput(const snapid::studio::ParsedCommandLine& command) {
    std::fputs(command.output.toLocal8Bit().constData(), command.exitCode == 0 ? stdout : stderr);
    return command.exitCode;
}

/// --help and --version answer without a display (no QApplication, no platform plugin).
int answerWithoutDisplay(int& argc, char** argv, const QStringList& arguments) {
    QCoreApplication core(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("SnapID"));
    QCoreApplication::setApplicationName(QStringLiteral("SnapID Studio"));
    // The answer alone on the terminal: the log's info lines (the language loaded) stay out.
    QLoggingCategory::setFilterRules(QStringLiteral("snapid.*.info=false"));
    snapid::studio::StudioTranslations translations;
    translations.install(snapid::studio::localeForLanguage(languageForHelp(arguments)));
    return printOutput(snapid::studio::parseStudioCommandLine(core.arguments()));
}

/// --exit-when-ready and --screenshot: once the window is drawn, print the start-up time or write
/// the screenshot, then quit; `exitCode` becomes 1 when the screenshot fails.
void finishScriptedRun(QApplication& app, snapid::studio::MainWindow& window,
                       const snapid::studio::StudioOptions& options, const QElapsedTimer& sinceStart, int& exitCode) {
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
}

} // namespace

int main(int argc, char** argv) {
    QElapsedTimer sinceStart;
    sinceStart.start();
    snapid::tuneAllocatorForTraining(); // the Studio trains models in-process

    const QStringList arguments = rawArguments(argc, argv);
    if (asksForHelpOrVersion(arguments)) return answerWithoutDisplay(argc, argv, arguments);

    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("SnapID"));
    QApplication::setApplicationName(QStringLiteral("SnapID Studio"));
    QApplication::setApplicationVersion(QStringLiteral(SNAPID_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral("org.snapid.Studio")); // installer/: icon and window grouping

    // After QApplication has taken its own arguments (-platform, -style, ...) out.
    const snapid::studio::ParsedCommandLine command = snapid::studio::parseStudioCommandLine(app.arguments());
    if (command.exitNow) return printOutput(command);
    const snapid::studio::StudioOptions& options = command.options;
    // The log first, so that it keeps the "Language ..." line; then the translators, before the
    // window is built: its texts are set once, in the language of this run.
    snapid::studio::MessageLog log;
    snapid::studio::StudioTranslations translations;
    translations.install(snapid::studio::localeForLanguage(
        options.language.isEmpty() ? snapid::studio::storedLanguage() : options.language));
    const bool scripted = !options.screenshotFile.isEmpty() || options.exitWhenReady;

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
    finishScriptedRun(app, window, options, sinceStart, exitCode);
    window.show();
    const int loopCode = app.exec();
    return exitCode != 0 ? exitCode : loopCode;
}
