// SPDX-License-Identifier: Apache-2.0
// `snapid simulate --append`: a dataset continued with a new plan (e.g. the one `snapid suggest`
// writes): its trials follow with continuing ids, nothing recorded changes, and plans that would
// not train together (another procedure) or a folder without a campaign are refused.
#include "CliRun.h"

#include "method/Dataset.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <iterator>
#include <string>

using snapid::testing::runSnapid;

namespace {

std::string readAll(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

class TestCliAppend : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;

    QString writePlan(const char* name, const char* rows) {
        const QString plan = _dir.filePath(QLatin1String(name));
        QFile file(plan);
        if (!file.open(QIODevice::WriteOnly)) return {};
        file.write(QByteArray("dx_mm,dtheta_z_deg\n") + rows);
        return plan;
    }

private slots:
    void moreOffsetsContinueTheDataset() {
        const QString out = _dir.filePath("line");
        const QString first = writePlan("first.csv", "-1,0\n0,0\n1,0\n");
        QCOMPARE(runSnapid({"simulate", "-o", out, "--plan", first, "--no-probing", "--in-order"}).exitCode, 0);
        const std::string t1 = readAll((out + "/trials/t0001_assembly.csv").toStdString());
        QVERIFY(!t1.empty());

        const QString more = writePlan("more.csv", "0.5,1\n-0.5,-1\n");
        const auto run = runSnapid({"simulate", "-o", out, "--plan", more, "--no-probing", "--in-order", "--append"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY2(run.out.contains("wrote 2 trials") && run.out.contains("3 already there, 5 in the plan"), qPrintable(run.out));
        const snapid::Dataset d = snapid::loadDataset(out.toStdString());
        QCOMPARE(d.trials.size(), size_t(5));
        QCOMPARE(d.trials[3].id, std::string("t0004"));
        QCOMPARE(d.trials[3].offset->dx_mm, 0.5);
        QCOMPARE(d.trials[4].id, std::string("t0005"));
        QCOMPARE(d.trials[4].offset->dtheta_z_deg, -1.0);
        QCOMPARE(readAll((out + "/trials/t0001_assembly.csv").toStdString()), t1); // nothing recorded changed
        // The extended campaign is complete: a resume has nothing left to run.
        const auto resume = runSnapid({"simulate", "-o", out, "--resume"});
        QVERIFY2(resume.exitCode == 0 && resume.out.contains("wrote 0 trials"), qPrintable(resume.out));
    }

    void plansThatDoNotTrainTogetherAreRefused() {
        const QString out = _dir.filePath("probing");
        const QString plan = writePlan("two.csv", "-1,0\n1,0\n");
        QCOMPARE(runSnapid({"simulate", "-o", out, "--plan", plan, "--no-probing"}).exitCode, 0);
        const std::string before = readAll((out + "/campaign.json").toStdString());
        const auto probing = runSnapid({"simulate", "-o", out, "--plan", plan, "--append"}); // with probing
        QCOMPARE(probing.exitCode, 1);
        QVERIFY2(probing.err.contains("campaign.json: procedure: the new plan's differs"), qPrintable(probing.err));
        QCOMPARE(readAll((out + "/campaign.json").toStdString()), before);

        const auto both = runSnapid({"simulate", "-o", out, "--plan", plan, "--append", "--resume"});
        QCOMPARE(both.exitCode, 2);
        const auto none = runSnapid({"simulate", "-o", _dir.filePath("nothing"), "--plan", plan, "--append"});
        QCOMPARE(none.exitCode, 1);
        QVERIFY2(none.err.contains("holds no campaign.json to append to"), qPrintable(none.err));
    }
};

QTEST_GUILESS_MAIN(TestCliAppend)
#include "tst_cli_append.moc"
