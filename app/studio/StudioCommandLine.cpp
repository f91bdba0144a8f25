#include "StudioCommandLine.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace snapid::studio {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("StudioCommandLine", text); }
} // namespace

ParsedCommandLine parseStudioCommandLine(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        tr("SnapID Studio: collect snap-fit insertion data, train and inspect the identification model, "
           "and watch the cell live."));
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, tr("Shows this help and exits."));
    const QCommandLineOption version(QStringLiteral("version"), tr("Shows the version and exits."));
    const QCommandLineOption project(QStringLiteral("project"),
                                     tr("Opens the project folder DIR (default: the last project)."), tr("DIR"));
    const QCommandLineOption cell(QStringLiteral("cell"),
                                  tr("The cell: 'virtual' (default) or a cell description FILE."), tr("FILE|virtual"),
                                  QStringLiteral("virtual"));
    const QCommandLineOption urdf(QStringLiteral("urdf"), tr("Shows the robot of the URDF FILE in the 3-D view."),
                                  tr("FILE"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        tr("Renders the window (or the view named by --view) to the PNG FILE and "
                                           "exits (0 on success)."),
                                        tr("FILE"));
    const QCommandLineOption view(QStringLiteral("view"),
                                  tr("With --screenshot: the view to render (trialBrowser, partViewer, ftPlot, "
                                     "scoreScatter, treeEditor, messageLog)."),
                                  tr("NAME"));
    const QCommandLineOption after(QStringLiteral("after"),
                                   tr("With --screenshot: waits MS milliseconds after the window is shown (default "
                                      "500)."),
                                   tr("MS"), QStringLiteral("500"));
    QCommandLineOption exitWhenReady(QStringLiteral("exit-when-ready"),
                                     tr("Prints the start-up time once the window is usable and exits."));
    exitWhenReady.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOptions({help, version, project, cell, urdf, screenshot, view, after, exitWhenReady});

    ParsedCommandLine result;
    const QString program = QStringLiteral("snapid-studio");
    if (!parser.parse(arguments)) {
        result.exitNow = true;
        result.exitCode = 2;
        result.output = program + QStringLiteral(": ") + parser.errorText() + QLatin1Char('\n') +
                        tr("Try 'snapid-studio --help'.") + QLatin1Char('\n');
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
                                 QStringLiteral(SNAPID_GIT_REVISION).isEmpty() ? tr("no git revision")
                                                                                : QStringLiteral(SNAPID_GIT_REVISION));
        return result;
    }
    const auto fail = [&](const QString& message) {
        result.exitNow = true;
        result.exitCode = 2;
        result.output = program + QStringLiteral(": ") + message + QLatin1Char('\n');
        return result;
    };
    if (!parser.positionalArguments().isEmpty())
        return fail(tr("unexpected argument '%1'").arg(parser.positionalArguments().front()));

    StudioOptions& o = result.options;
    o.projectFolder = parser.value(project);
    o.cell = parser.value(cell);
    if (o.cell.isEmpty()) return fail(tr("--cell needs 'virtual' or a cell description file"));
    o.urdfFile = parser.value(urdf);
    o.screenshotFile = parser.value(screenshot);
    o.screenshotView = parser.value(view);
    if (!o.screenshotView.isEmpty() && o.screenshotFile.isEmpty()) return fail(tr("--view needs --screenshot FILE"));
    bool ok = false;
    o.screenshotAfter_ms = parser.value(after).toInt(&ok);
    if (!ok || o.screenshotAfter_ms < 0)
        return fail(tr("--after: '%1' is not a number of milliseconds").arg(parser.value(after)));
    o.exitWhenReady = parser.isSet(exitWhenReady);
    return result;
}

} // namespace snapid::studio
