// SPDX-License-Identifier: Apache-2.0
// The training options of `snapid train` come from the core's one description per setting
// (TrainingSettingSpecs): their --help lines, the values they accept and their messages.
#include "CliRun.h"

#include "method/TrainingSettingSpecs.h"

#include <QTemporaryDir>
#include <QTest>

using snapid::testing::runSnapid;

namespace {

QString text(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

/// The --help line of option `name`, whitespace folded (the table pads its columns).
QString helpLine(const QString& help, const QString& name) {
    const QStringList lines = help.split('\n');
    for (qsizetype i = 0; i < lines.size(); ++i) {
        if (!lines[i].trimmed().startsWith("--" + name + " ")) continue;
        // An option too long for its column has its help on the next, indented line.
        const bool wrapped = i + 1 < lines.size() && lines[i + 1].startsWith("          ");
        return (wrapped ? lines[i] + " " + lines[i + 1] : lines[i]).simplified();
    }
    return {};
}

} // namespace

class TestCliOptions : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _help;

private slots:
    void initTestCase() {
        const auto run = runSnapid({"train", "--help"});
        QCOMPARE(run.exitCode, 0);
        _help = run.out;
    }

    void choiceHelpLinesComeFromTheDescription() {
        QCOMPARE(int(snapid::trainingChoiceSpecs().size()), 6);
        for (const snapid::ChoiceSettingInfo& info : snapid::trainingChoiceSpecs()) {
            const QString line = helpLine(_help, info.option);
            QVERIFY2(!line.isEmpty(), info.option);
            const QString expected = "--" + QString(info.option) + " " + text(snapid::choicesText(info, "|")) + " " +
                                     QString::fromStdString(snapid::choiceHelp(info));
            QCOMPARE(line, expected);
            QVERIFY2(info.accepts(info.fallback), info.key); // the default is one of the choices
        }
    }

    void numericHelpLinesComeFromTheDescription() {
        for (const snapid::TrainingSettingSpec& spec : snapid::trainingSettingSpecs()) {
            if (!spec.info.option) continue;
            const QString line = helpLine(_help, spec.info.option);
            QVERIFY2(line.endsWith(QString::fromStdString(snapid::settingHelp(spec.info, spec.fallback()))),
                     qPrintable(line));
        }
    }

    // Every listed choice gets past the option parser (the run stops at the missing dataset,
    // exit 1, not at a usage error, exit 2); another value is refused naming the option.
    void everyChoiceIsAcceptedAndAnotherRefused() {
        const QString missing = _dir.filePath("no-such-dataset");
        const QString model = _dir.filePath("m.json");
        for (const snapid::ChoiceSettingInfo& info : snapid::trainingChoiceSpecs()) {
            for (std::string_view choice : info.choices) {
                const auto run = runSnapid({"train", missing, "-o", model, "--" + QString(info.option), text(choice)});
                QVERIFY2(run.exitCode == 1 && run.err.contains("no-such-dataset"), qPrintable(run.err));
            }
            const auto refused = runSnapid({"train", missing, "-o", model, "--" + QString(info.option), "wavelet"});
            QCOMPARE(refused.exitCode, 2);
            const QString message = "snapid train: option --" + QString(info.option) + ": expected one of " +
                                    text(snapid::choicesText(info, ", ")) + ", got \"wavelet\"";
            QVERIFY2(refused.err.contains(message), qPrintable(refused.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestCliOptions)
#include "tst_cli_options.moc"
