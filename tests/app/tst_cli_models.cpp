// SPDX-License-Identifier: Apache-2.0
// snapid models as a line PC's script runs it: list, active, deploy (validated, gated), rollback.
#include "CliRun.h"
#include "SyntheticData.h"

#include "project/Project.h"

#include "method/Dataset.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <fstream>

using namespace snapid;
namespace fs = std::filesystem;

namespace {

using Run = snapid::testing::CliRun;
using snapid::testing::runSnapid;

testing::SyntheticSpec spec(uint64_t seed) {
    testing::SyntheticSpec s;
    s.trialsPerState = 6;
    s.probing = false;
    s.amplitudeJitter = {0.4, 0.4, 1.0, 0.01, 0.015, 0.015}; // well separated: the good model passes
    s.seed = seed;
    return s;
}

} // namespace

class TestCliModels : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _project, _valid, _good, _bad, _broken;

    Run models(QStringList args) { return runSnapid(QStringList{"models", "--project", _project} + args); }

private slots:
    void initTestCase() {
        QVERIFY(_dir.isValid());
        _project = _dir.filePath("project");
        auto project = project::Project::create(_project.toStdString(), "CLI models");
        Dataset train = testing::syntheticDataset(spec(7));
        project.saveDataset(train, "train");
        project.setActiveDataset("train");
        project.save();
        _valid = _dir.filePath("valid");
        saveDataset(testing::syntheticDataset(spec(99)), _valid.toStdString());

        TrainingSettings settings;
        settings.folds = 3;
        settings.fpca.components = 2;
        _good = _dir.filePath("good.json");
        saveModel(trainModel(train, settings), _good.toStdString());
        // Labels shuffled among the trials: a model that has learnt nothing fails the gate.
        Dataset shuffled = train;
        for (size_t i = 0; i < shuffled.trials.size(); ++i)
            shuffled.trials[i].state = train.trials[(i * 7 + 3) % train.trials.size()].state;
        _bad = _dir.filePath("bad.json");
        saveModel(trainModel(shuffled, settings), _bad.toStdString());
        // A model file with one wrong field.
        std::ifstream in(_good.toStdString());
        nlohmann::json doc = nlohmann::json::parse(in);
        doc["settings"]["svm"]["C"] = -1;
        _broken = _dir.filePath("broken.json");
        std::ofstream(_broken.toStdString()) << doc.dump();
    }

    void anEmptyRegistrySaysSo() {
        Run r = models({"list"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("no model deployed yet"), qPrintable(r.out));
        r = models({"active"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("no active model"), qPrintable(r.err));
    }

    void deployValidatesAndGivesOneThenTwo() {
        Run r = models({"deploy", _good, "--validate", _valid, "--note", "first on the line", "--threads", "2",
                        "--min-success", "0.6", "--node-floor", "0.4"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("validation: validation dataset"), qPrintable(r.out));
        QVERIFY2(r.out.contains("acceptance gate: success >= 60.0 %, every node >= 40.0 %: passed"), qPrintable(r.out));
        QVERIFY2(r.out.contains("deployed v0001 (active)"), qPrintable(r.out));
        // Without --validate: cross-validation on the project's active dataset, with the model's settings.
        r = models({"deploy", _good, "--note", "second", "--source", "trained", "--min-success", "0.5",
                   "--node-floor", "0.4"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("validation: 3-fold cross-validation"), qPrintable(r.out));
        QVERIFY2(r.err.contains("validating: fold 3 of 3"), qPrintable(r.err));
        QVERIFY2(r.out.contains("deployed v0002 (active, was v0001)"), qPrintable(r.out));
        r = models({"active"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, QStringLiteral("v0002\n"));
        QVERIFY(fs::exists(fs::path(_project.toStdString()) / "models" / "v0002" / "model.json"));
    }

    void aModelFailingTheGateIsRefusedWithItsReasons() {
        Run r = models({"deploy", _bad, "--validate", _valid, "--note", "shuffled"});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("deploy refused") && r.err.contains("bad.json") && r.err.contains("--force"),
                 qPrintable(r.err));
        QVERIFY2(r.out.contains("FAILED") && r.out.contains("is below the minimum 80.0 %"), qPrintable(r.out));
        QCOMPARE(models({"active"}).out, QStringLiteral("v0002\n")); // nothing changed
        r = models({"deploy", _bad, "--validate", _valid, "--note", "shuffled, forced", "--force"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("deployed v0003"), qPrintable(r.out));
    }

    // The gate the Studio saves in project.json (settings.acceptance_gate) is the deploy's gate:
    // a project gate above the model's validation success refuses it, naming that gate; options
    // still replace it.
    void theProjectsGateDecidesTheDeploy() {
        const QString folder = _dir.filePath("gated-project");
        {
            auto project = project::Project::create(folder.toStdString(), "gated");
            project.saveDataset(testing::syntheticDataset(spec(7)), "train");
            project.setActiveDataset("train");
            project.save();
        }
        const auto deploy = [&](QStringList extra) {
            return runSnapid(QStringList{"models", "--project", folder, "deploy", _good, "--validate", _valid} + extra);
        };
        Run r = deploy({"--min-success", "0", "--node-floor", "0"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        const QJsonObject entry = QJsonDocument::fromJson(
            runSnapid({"models", "--project", folder, "list", "--json"}).out.toUtf8()).object()["versions"].toArray()[0]
            .toObject();
        const double success = entry["report"].toObject()["success_rate"].toDouble();
        QVERIFY2(success > 0.5 && success < 1.0, qPrintable(QString::number(success)));

        // A project gate between that success and 100 %: refused, the reason naming the project's gate.
        const double strict = (success + 1.0) / 2.0;
        {
            auto project = project::Project::open(folder.toStdString());
            project.settings()["acceptance_gate"] = {{"min_validation_success", strict}, {"node_floor", 0.0}};
            project.save();
        }
        r = deploy({});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("deploy refused") && r.err.contains("project.json (settings.acceptance_gate)") &&
                     r.err.contains("is below the minimum " + QString::number(100.0 * strict, 'f', 1) + " %"),
                 qPrintable(r.err));
        QVERIFY2(r.out.contains("acceptance gate: success >= " + QString::number(100.0 * strict, 'f', 1) +
                                " %, every node >= 0.0 %: FAILED"),
                 qPrintable(r.out));
        QCOMPARE(runSnapid({"models", "--project", folder, "active"}).out, QStringLiteral("v0001\n"));
        // --min-success replaces the project's bound.
        r = deploy({"--min-success", "0.5"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
        QVERIFY2(r.out.contains("deployed v0002"), qPrintable(r.out));
        // A project gate outside [0, 1] is named and the core's default stands.
        {
            auto project = project::Project::open(folder.toStdString());
            project.settings()["acceptance_gate"]["min_validation_success"] = 1.5;
            project.save();
        }
        r = deploy({"--node-floor", "0"});
        QVERIFY2(r.err.contains("settings.acceptance_gate.min_validation_success: expected a number in [0, 1], got 1.5"),
                 qPrintable(r.err));
        QVERIFY2(r.out.contains("acceptance gate: success >= 80.0 %"), qPrintable(r.out));
    }

    void listShowsEveryVersionAndTheActiveOne() {
        Run r = models({"list"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
        QVERIFY2(lines.size() == 5, qPrintable(r.out)); // header, 3 versions, the active line
        QVERIFY(lines[0].contains("version") && lines[0].contains("success") && lines[0].contains("note"));
        QVERIFY2(lines[1].startsWith("  v0001") && lines[1].contains("imported") && lines[1].contains("first on the line"),
                 qPrintable(lines[1]));
        QVERIFY(lines[2].contains("trained") && lines[2].contains("second"));
        QVERIFY2(lines[3].startsWith("* v0003") && lines[3].contains("%"), qPrintable(lines[3]));
        const std::string digest = datasetDigest(project::Project::open(_project.toStdString()).loadActiveDataset());
        QVERIFY(lines[1].contains(QString::fromStdString(digest.substr(0, 8))));
        QCOMPARE(lines[4], QStringLiteral("* active: v0003"));

        r = models({"list", "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject doc = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(doc["active_version"].toInt(), 3);
        const QJsonArray versions = doc["versions"].toArray();
        QCOMPARE(versions.size(), 3);
        QCOMPARE(versions[0].toObject()["note"].toString(), QStringLiteral("first on the line"));
        QVERIFY(versions[2].toObject()["active"].toBool());
        QVERIFY(!versions[2].toObject()["report"].toObject()["gate"].toObject()["passed"].toBool());
    }

    void rollbackRestoresAnEarlierVersion() {
        Run r = models({"rollback", "v0001"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(r.out, QStringLiteral("active: v0001 (was v0003)\n"));
        QCOMPARE(models({"active"}).out, QStringLiteral("v0001\n"));
        QVERIFY(models({"list"}).out.contains("* v0001"));
        r = models({"rollback", "9"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("v0009"), qPrintable(r.err));
        QCOMPARE(models({"active"}).out, QStringLiteral("v0001\n"));
    }

    void errorsNameTheFileAndField() {
        Run r = models({"deploy", _broken, "--force"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("broken.json") && r.err.contains("settings.svm.C"), qPrintable(r.err));
        r = models({"deploy", _good, "--validate", _dir.filePath("nowhere")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("nowhere"), qPrintable(r.err));
        r = runSnapid({"models", "list"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--project"), qPrintable(r.err));
        r = models({"promote"});
        QCOMPARE(r.exitCode, 2);
        r = models({"deploy", _good, "--min-success", "80"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--min-success"), qPrintable(r.err));
        // A damaged registry.json: the message names the file and the field.
        const fs::path registry = fs::path(_project.toStdString()) / "models" / "registry.json";
        std::ifstream in(registry);
        nlohmann::json doc = nlohmann::json::parse(in);
        doc["active_version"] = "one";
        std::ofstream(registry) << doc.dump();
        r = models({"active"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("registry.json") && r.err.contains("registry.json: active_version:"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCliModels)
#include "tst_cli_models.moc"
