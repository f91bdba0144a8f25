// SPDX-License-Identifier: Apache-2.0
#include "StudioCommandLine.h"

#include "LanguageSetting.h"
#include "StudioTranslations.h"
#include "method/BuildInfo.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace snapid::studio {

namespace {
// Free functions have no tr() of their own: this gives them one context that lupdate sees too.
struct CommandLineText {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::StudioCommandLine)
};
} // namespace

ParsedCommandLine parseStudioCommandLine(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        CommandLineText::tr("SnapID Studio: collect snap-fit insertion data, train and inspect the identification model, "
           "and watch the cell live."));
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, CommandLineText::tr("Shows this help and exits."));
    const QCommandLineOption version(QStringLiteral("version"), CommandLineText::tr("Shows the version and exits."));
    const QCommandLineOption project(QStringLiteral("project"),
                                     CommandLineText::tr("Opens the project folder DIR (default: the last project)."), CommandLineText::tr("DIR"));
    const QCommandLineOption cell(QStringLiteral("cell"),
                                  CommandLineText::tr("The cell: 'virtual' (default) or a cell description FILE."), CommandLineText::tr("FILE|virtual"),
                                  QStringLiteral("virtual"));
    const QCommandLineOption urdf(QStringLiteral("urdf"), CommandLineText::tr("Shows the robot of the URDF FILE in the 3-D view."),
                                  CommandLineText::tr("FILE"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        CommandLineText::tr("Renders the window (or the view named by --view) to the PNG FILE and "
                                           "exits (0 on success)."),
                                        CommandLineText::tr("FILE"));
    const QCommandLineOption view(QStringLiteral("view"),
                                  CommandLineText::tr("With --screenshot: the view to render (trialBrowser, partViewer, ftPlot, "
                                     "scoreScatter, treeEditor, messageLog)."),
                                  CommandLineText::tr("NAME"));
    const QCommandLineOption after(QStringLiteral("after"),
                                   CommandLineText::tr("With --screenshot: waits MS milliseconds after the window is shown (default "
                                      "500)."),
                                   CommandLineText::tr("MS"), QStringLiteral("500"));
    const QCommandLineOption language(QStringLiteral("language"),
                                      CommandLineText::tr("The language of this run: 'system' or one of %1 (default: the "
                                                          "language chosen in the View menu).")
                                          .arg(StudioTranslations::availableLanguages().join(QStringLiteral(", "))),
                                      CommandLineText::tr("CODE"));
    QCommandLineOption exitWhenReady(QStringLiteral("exit-when-ready"),
                                     CommandLineText::tr("Prints the start-up time once the window is usable and exits."));
    exitWhenReady.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOptions({help, version, project, cell, urdf, screenshot, view, after, language, exitWhenReady});

    ParsedCommandLine result;
    const QString program = QStringLiteral("snapid-studio");
    if (!parser.parse(arguments)) {
        result.exitNow = true;
        result.exitCode = 2;
        result.output = program + QStringLiteral(": ") + parser.errorText() + QLatin1Char('\n') +
                        CommandLineText::tr("Try 'snapid-studio --help'.") + QLatin1Char('\n');
        return result;
    }
    if (parser.isSet(help)) {
        result.exitNow = true;
        result.output = parser.helpText();
        return result;
    }
    if (parser.isSet(version)) {
        result.exitNow = true;
        result.output = QStringLiteral("%1 %2 (%3)\n")
                            .arg(program, QStringLiteral(SNAPID_VERSION),
                                 snapid::gitRevision().empty()
                                     ? CommandLineText::tr("no git revision")
                                     : QString::fromStdString(snapid::gitRevision()));
        return result;
    }
    const auto fail = [&](const QString& message) {
        result.exitNow = true;
        result.exitCode = 2;
        result.output = program + QStringLiteral(": ") + message + QLatin1Char('\n');
        return result;
    };
    if (!parser.positionalArguments().isEmpty())
        return fail(CommandLineText::tr("unexpected argument '%1'").arg(parser.positionalArguments().front()));

    StudioOptions& o = result.options;
    o.projectFolder = parser.value(project);
    o.cell = parser.value(cell);
    if (o.cell.isEmpty()) return fail(CommandLineText::tr("--cell needs 'virtual' or a cell description file"));
    o.urdfFile = parser.value(urdf);
    o.screenshotFile = parser.value(screenshot);
    o.screenshotView = parser.value(view);
    if (!o.screenshotView.isEmpty() && o.screenshotFile.isEmpty()) return fail(CommandLineText::tr("--view needs --screenshot FILE"));
    bool ok = false;
    o.screenshotAfter_ms = parser.value(after).toInt(&ok);
    if (!ok || o.screenshotAfter_ms < 0)
        return fail(CommandLineText::tr("--after: '%1' is not a number of milliseconds").arg(parser.value(after)));
    o.exitWhenReady = parser.isSet(exitWhenReady);
    if (parser.isSet(language)) {
        o.language = parser.value(language).trimmed();
        if (o.language != QLatin1String(kSystemLanguage) && !StudioTranslations::availableLanguages().contains(o.language))
            return fail(CommandLineText::tr("--language: '%1' is not 'system' or one of %2")
                            .arg(o.language, StudioTranslations::availableLanguages().join(QStringLiteral(", "))));
    }
    return result;
}

} // namespace snapid::studio
