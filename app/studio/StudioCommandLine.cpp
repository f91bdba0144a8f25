// SPDX-License-Identifier: Apache-2.0
#include "StudioCommandLine.h"

#include "LanguageSetting.h"
#include "StudioTranslations.h"
#include "method/BuildInfo.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <optional>

namespace snapid::studio {

namespace {
// Free functions have no tr() of their own: this gives them one context that lupdate sees too.
struct CommandLineText {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::StudioCommandLine)
};

// The options in the order --help lists them.
struct CommandLineOptions {
    QCommandLineOption help;
    QCommandLineOption version;
    QCommandLineOption project;
    QCommandLineOption cell;
    QCommandLineOption urdf;
    QCommandLineOption screenshot;
    QCommandLineOption view;
    QCommandLineOption after;
    QCommandLineOption language;
    QCommandLineOption exitWhenReady;
};

CommandLineOptions makeOptions() {
    CommandLineOptions o{
        .help = QCommandLineOption({QStringLiteral("h"), QStringLiteral("help")}, CommandLineText::tr("Shows this help and exits.")),
        .version = QCommandLineOption(QStringLiteral("version"), CommandLineText::tr("Shows the version and exits.")),
        .project = QCommandLineOption(QStringLiteral("project"),
                                     CommandLineText::tr("Opens the project folder DIR (default: the last project)."), CommandLineText::tr("DIR")),
        .cell = QCommandLineOption(QStringLiteral("cell"),
                                  CommandLineText::tr("The cell: 'virtual' (default) or a cell description FILE."), CommandLineText::tr("FILE|virtual"),
                                  QStringLiteral("virtual")),
        .urdf = QCommandLineOption(QStringLiteral("urdf"), CommandLineText::tr("Shows the robot of the URDF FILE in the 3-D view."),
                                  CommandLineText::tr("FILE")),
        .screenshot = QCommandLineOption(QStringLiteral("screenshot"),
                                        CommandLineText::tr("Renders the window (or the view named by --view) to the PNG FILE and "
                                           "exits (0 on success)."),
                                        CommandLineText::tr("FILE")),
        .view = QCommandLineOption(QStringLiteral("view"),
                                  CommandLineText::tr("With --screenshot: the view to render (trialBrowser, partViewer, ftPlot, "
                                     "scoreScatter, treeEditor, messageLog)."),
                                  CommandLineText::tr("NAME")),
        .after = QCommandLineOption(QStringLiteral("after"),
                                   CommandLineText::tr("With --screenshot: waits MS milliseconds after the window is shown (default "
                                      "500)."),
                                   CommandLineText::tr("MS"), QStringLiteral("500")),
        .language = QCommandLineOption(QStringLiteral("language"),
                                      CommandLineText::tr("The language of this run: 'system' or one of %1 (default: the "
                                                          "language chosen in the View menu).")
                                          .arg(StudioTranslations::availableLanguages().join(QStringLiteral(", "))),
                                      CommandLineText::tr("CODE")),
        .exitWhenReady = QCommandLineOption(QStringLiteral("exit-when-ready"),
                                     CommandLineText::tr("Prints the start-up time once the window is usable and exits.")),
    };
    o.exitWhenReady.setFlags(QCommandLineOption::HiddenFromHelp);
    return o;
}

const QString kProgram = QStringLiteral("snapid-studio");

ParsedCommandLine exitWith(int exitCode, const QString& output) {
    ParsedCommandLine result;
    result.exitNow = true;
    result.exitCode = exitCode;
    result.output = output;
    return result;
}

QString versionText() {
    return QStringLiteral("%1 %2 (%3)\n")
        .arg(kProgram, QStringLiteral(SNAPID_VERSION),
             snapid::gitRevision().empty() ? CommandLineText::tr("no git revision")
                                           : QString::fromStdString(snapid::gitRevision()));
}

/// Fills `o` from the parsed options; the message of the first one that is wrong.
std::optional<QString> readOptions(const QCommandLineParser& parser, const CommandLineOptions& options, StudioOptions& o) {
    if (!parser.positionalArguments().isEmpty())
        return CommandLineText::tr("unexpected argument '%1'").arg(parser.positionalArguments().front());
    o.projectFolder = parser.value(options.project);
    o.cell = parser.value(options.cell);
    if (o.cell.isEmpty()) return CommandLineText::tr("--cell needs 'virtual' or a cell description file");
    o.urdfFile = parser.value(options.urdf);
    o.screenshotFile = parser.value(options.screenshot);
    o.screenshotView = parser.value(options.view);
    if (!o.screenshotView.isEmpty() && o.screenshotFile.isEmpty()) return CommandLineText::tr("--view needs --screenshot FILE");
    bool ok = false;
    o.screenshotAfter_ms = parser.value(options.after).toInt(&ok);
    if (!ok || o.screenshotAfter_ms < 0)
        return CommandLineText::tr("--after: '%1' is not a number of milliseconds").arg(parser.value(options.after));
    o.exitWhenReady = parser.isSet(options.exitWhenReady);
    if (parser.isSet(options.language)) {
        o.language = parser.value(options.language).trimmed();
        if (o.language != QLatin1String(kSystemLanguage) && !StudioTranslations::availableLanguages().contains(o.language))
            return CommandLineText::tr("--language: '%1' is not 'system' or one of %2")
                .arg(o.language, StudioTranslations::availableLanguages().join(QStringLiteral(", ")));
    }
    return std::nullopt;
}
} // namespace

ParsedCommandLine parseStudioCommandLine(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        CommandLineText::tr("SnapID Studio: collect snap-fit insertion data, train and inspect the identification model, "
           "and watch the cell live."));
    const CommandLineOptions options = makeOptions();
    parser.addOptions({options.help, options.version, options.project, options.cell, options.urdf, options.screenshot,
                       options.view, options.after, options.language, options.exitWhenReady});

    if (!parser.parse(arguments))
        return exitWith(2, kProgram + QStringLiteral(": ") + parser.errorText() + QLatin1Char('\n') +
                               CommandLineText::tr("Try 'snapid-studio --help'.") + QLatin1Char('\n'));
    if (parser.isSet(options.help)) return exitWith(0, parser.helpText());
    if (parser.isSet(options.version)) return exitWith(0, versionText());
    ParsedCommandLine result;
    if (const auto error = readOptions(parser, options, result.options)) {
        result.exitNow = true;
        result.exitCode = 2;
        result.output = kProgram + QStringLiteral(": ") + *error + QLatin1Char('\n');
    }
    return result;
}

} // namespace snapid::studio
