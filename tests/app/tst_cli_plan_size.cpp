// SPDX-License-Identifier: Apache-2.0
// `snapid simulate` warns on stderr, before the first trial and without failing, when its plan is
// too small to train a model with the default settings (issue 13, item 5).
#include "CliRun.h"

#include "method/Dataset.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using snapid::testing::runSnapid;

class TestCliPlanSize : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;

private slots:
    // The 5 x 5 grid (1 mm, 1 deg steps): state 1 only at the centre and two trials of each
    // single-axis error, so a node of states 1 and 2 keeps 2 of its 3 trials per fold.
    void smallGridWarnsAndStillRuns() {
        const QString out = _dir.filePath("grid25");
        const auto run = runSnapid({"simulate", "-o", out, "--step-x", "1", "--step-theta", "1", "--no-probing"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.contains("simulate: warning: this plan is too small for the default settings (5 folds, "
                                  "p 2) at every tree node: states 1 and 2 get 1 and 2 trials"),
                 qPrintable(run.err));
        // What training does there (it does not stop): the node's warning of `snapid train`.
        QVERIFY2(run.err.contains("too few to fit 2 fPCA scores: the node uses 1 score instead"), qPrintable(run.err));
        // The warning comes before the trials, and the campaign is written all the same.
        QVERIFY(run.err.indexOf("warning") < run.err.indexOf("trials"));
        QCOMPARE(snapid::loadDataset(out.toStdString()).trials.size(), size_t(25));
    }

    void oneOffsetReachesOneState() {
        const QString plan = _dir.filePath("one.csv");
        QFile file(plan);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("dx_mm,dtheta_z_deg\n0,0\n");
        file.close();
        const auto run = runSnapid({"simulate", "-o", _dir.filePath("one"), "--plan", plan, "--no-probing"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.contains("the plan reaches 1 state(s); training needs trials of at least two states"),
                 qPrintable(run.err));
    }

    // The paper's 81-offset grid trains: no warning.
    void paperGridDoesNotWarn() {
        const auto run = runSnapid({"simulate", "-o", _dir.filePath("grid81"), "--no-probing"});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(!run.err.contains("warning"), qPrintable(run.err));
    }
};

QTEST_GUILESS_MAIN(TestCliPlanSize)
#include "tst_cli_plan_size.moc"
