// SPDX-License-Identifier: Apache-2.0
// Labelled F/T data of another shape through the command line (issue 13, item 6): three states
// that are not 1..3, 15 samples over 0.28 s, no offsets, no probing phases; train, identify and
// evaluate as a user would, and the refusal of the default t_span naming the trial and phase.
#include "CliRun.h"
#include "LabelledSets.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace snapid::testing;

class TestCliLabelledData : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _train, _valid;

private slots:
    void initTestCase() {
        LabelledSetShape shape{{2, 5, 7}, 30, 15, 50.0, 11};
        _train = _dir.filePath("train");
        snapid::saveDataset(separableSet(shape), _train.toStdString());
        shape.trialsPerState = 100;
        shape.seed = 12;
        _valid = _dir.filePath("valid");
        snapid::saveDataset(separableSet(shape), _valid.toStdString());
    }

    void trainIdentifyEvaluate() {
        const QString model = _dir.filePath("model.json");
        const auto train = runSnapid({"train", _train, "-o", model, "--t-span", "0.28"});
        QCOMPARE(train.exitCode, 0);
        QVERIFY2(train.out.contains("leaves: 2=") && train.out.contains("trained on 90 trials"), qPrintable(train.out));

        const auto identify = runSnapid({"identify", model, _valid});
        QCOMPARE(identify.exitCode, 0);
        QVERIFY2(identify.out.contains("probing only:                         0/0  n/a"), qPrintable(identify.out));
        QVERIFY2(identify.out.contains("(probed 0, improved 0, deteriorated 0)"), qPrintable(identify.out));

        const auto evaluate = runSnapid({"evaluate", _train, _valid, "--t-span", "0.28"});
        QCOMPARE(evaluate.exitCode, 0);
        // Separable by construction: at least 297 of the 300 held-out trials.
        const QRegularExpression correct(QStringLiteral("0\\.28\\s+(\\d+)/300"));
        const auto match = correct.match(evaluate.out);
        QVERIFY2(match.hasMatch() && match.captured(1).toInt() >= 297, qPrintable(evaluate.out));
    }

    void defaultTSpanIsRefusedNamingTheTrial() {
        const auto train = runSnapid({"train", _train, "-o", _dir.filePath("refused.json")});
        QCOMPARE(train.exitCode, 1);
        QVERIFY2(train.err.contains("trial t0000, phase assembly: profile ends at 0.28 s, shorter than t_span 2.00 s"),
                 qPrintable(train.err));
    }
};

QTEST_GUILESS_MAIN(TestCliLabelledData)
#include "tst_cli_labelled_data.moc"
