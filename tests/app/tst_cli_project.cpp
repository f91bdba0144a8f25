// SPDX-License-Identifier: Apache-2.0
// snapid project init / info: a project made on the command line is one the Studio and
// `snapid models` open (project.json, the copied dataset, the cell), and bad input is refused
// before anything is written.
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

#include <filesystem>
#include <fstream>

using namespace snapid;
namespace fs = std::filesystem;
using snapid::testing::CliRun;
using snapid::testing::runSnapid;

class TestCliProject : public QObject {
    Q_OBJECT
    QTemporaryDir _dir;
    QString _dataset;

private slots:
    void initTestCase() {
        QVERIFY(_dir.isValid());
        testing::SyntheticSpec spec;
        spec.trialsPerState = 6;
        spec.probing = false;
        spec.amplitudeJitter = {0.4, 0.4, 1.0, 0.01, 0.015, 0.015};
        Dataset d = testing::syntheticDataset(spec);
        d.name = "campaign1";
        d.trials.back().state.reset(); // one unlabelled trial
        _dataset = _dir.filePath("campaign1");
        saveDataset(d, _dataset.toStdString());
    }

    void initWithADatasetMakesAProjectModelsCanDeployTo() {
        const QString folder = _dir.filePath("cellproject");
        const CliRun r = runSnapid({"project", "init", folder, "--dataset", _dataset, "--cell",
                                    QStringLiteral(SNAPID_RESOURCES_DIR "/cells/emulated.json")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains("created project 'cellproject'"));
        const project::Project p = project::Project::open(folder.toStdString());
        QCOMPARE(QString::fromStdString(p.activeDataset()), QStringLiteral("campaign1"));
        QCOMPARE(p.datasetNames(), std::vector<std::string>{"campaign1"});
        QCOMPARE(p.loadActiveDataset().trials.size(), std::size_t(9 * 6));
        // The cell is kept relative to the project folder and resolves to the file given.
        QVERIFY(fs::path(p.cell()).is_relative());
        QCOMPARE(fs::canonical(p.folder() / p.cell()), fs::canonical(SNAPID_RESOURCES_DIR "/cells/emulated.json"));

        const CliRun info = runSnapid({"project", "info", folder, "--json"});
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        const QJsonObject o = QJsonDocument::fromJson(info.out.toUtf8()).object();
        QCOMPARE(o["name"].toString(), QStringLiteral("cellproject"));
        QCOMPARE(o["active_dataset"].toString(), QStringLiteral("campaign1"));
        const QJsonObject d = o["datasets"].toArray().at(0).toObject();
        QCOMPARE(d["trials"].toInt(), 54);
        QCOMPARE(d["labelled"].toInt(), 53);
        QCOMPARE(o["models"].toArray().size(), 0);

        // snapid models works on it without the Studio: deploy cross-validates on the active dataset.
        TrainingSettings settings;
        settings.folds = 3;
        settings.fpca.components = 2;
        const QString model = _dir.filePath("model.json");
        saveModel(trainModel(loadDataset(_dataset.toStdString()), settings), model.toStdString());
        const CliRun deploy = runSnapid({"models", "--project", folder, "deploy", model, "--threads", "2", "--force"});
        QVERIFY2(deploy.exitCode == 0, qPrintable(deploy.out + deploy.err));
        QVERIFY(deploy.out.contains("deployed v0001"));
        const CliRun after = runSnapid({"project", "info", folder});
        QVERIFY2(after.exitCode == 0, qPrintable(after.err));
        QVERIFY2(after.out.contains("models:   1 (active: v0001)"), qPrintable(after.out));
        QVERIFY(after.out.contains("campaign1: 54 trials, 53 labelled, 0 excluded"));
    }

    void initDefaultsToTheVirtualCell() {
        const QString folder = _dir.filePath("plain");
        const CliRun r = runSnapid({"project", "init", folder, "--name", "Line 3"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const project::Project p = project::Project::open(folder.toStdString());
        QCOMPARE(QString::fromStdString(p.name()), QStringLiteral("Line 3"));
        QVERIFY(p.isVirtualCell());
        QVERIFY(p.datasetNames().empty());
        const CliRun info = runSnapid({"project", "info", folder});
        QVERIFY(info.out.contains("cell:     virtual"));
        QVERIFY(info.out.contains("datasets: 0 (active: (none))"));
    }

    void badInputIsRefusedBeforeAnythingIsWritten() {
        // An existing project.
        const QString existing = _dir.filePath("plain2");
        QCOMPARE(runSnapid({"project", "init", existing}).exitCode, 0);
        const CliRun again = runSnapid({"project", "init", existing});
        QCOMPARE(again.exitCode, 1);
        QVERIFY(again.err.contains("already a project"));
        // A bad cell description, a missing dataset: no folder is left behind.
        const QString badCell = _dir.filePath("bad-cell.json");
        std::ofstream(badCell.toStdString()) << "{\"format\": \"snapid-cell\", \"version\": 1, \"kind\": \"nonsense\"}";
        const QString noCell = _dir.filePath("nocell");
        const CliRun cell = runSnapid({"project", "init", noCell, "--cell", badCell});
        QCOMPARE(cell.exitCode, 1);
        QVERIFY2(cell.err.contains("bad-cell.json"), qPrintable(cell.err));
        QVERIFY(!fs::exists(noCell.toStdString()));
        const QString noData = _dir.filePath("nodata");
        const CliRun data = runSnapid({"project", "init", noData, "--dataset", _dir.filePath("missing")});
        QCOMPARE(data.exitCode, 1);
        QVERIFY2(data.err.contains("missing"), qPrintable(data.err));
        QVERIFY(!fs::exists(noData.toStdString()));
        // Usage.
        QCOMPARE(runSnapid({"project", "remove", existing}).exitCode, 2);
        QCOMPARE(runSnapid({"project", "info", existing, "--cell", badCell}).exitCode, 2);
        const CliRun notAProject = runSnapid({"project", "info", _dir.filePath("nowhere")});
        QCOMPARE(notAProject.exitCode, 1);
        QVERIFY(notAProject.err.contains("nowhere"));
    }
};

QTEST_GUILESS_MAIN(TestCliProject)
#include "tst_cli_project.moc"
