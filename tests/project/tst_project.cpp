// SPDX-License-Identifier: Apache-2.0
// The project folder without a window: create, open, save, and clear errors for a bad project.json.
#include "project/Project.h"

#include "method/Error.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using snapid::project::Project;
namespace fs = std::filesystem;

namespace {
void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
}

QString openError(const fs::path& folder) {
    try {
        Project::open(folder);
    } catch (const snapid::DataError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}
} // namespace

class TestProject : public QObject {
    Q_OBJECT
private slots:
    void createWritesTheFolderLayout() {
        QTemporaryDir dir;
        const fs::path folder = fs::path(dir.path().toStdString()) / "cellA";
        const Project project = Project::create(folder, "Cell A");
        QVERIFY(fs::exists(folder / "project.json"));
        QVERIFY(fs::is_directory(folder / "datasets"));
        QVERIFY(fs::is_directory(folder / "models"));
        QCOMPARE(project.name(), std::string("Cell A"));
        QVERIFY(project.isVirtualCell());
        // A second create on the same folder refuses to overwrite it.
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, Project::create(folder, "again"));
    }

    void roundTripKeepsEveryFieldAndUnknownKeys() {
        QTemporaryDir dir;
        const fs::path folder = dir.path().toStdString();
        Project project = Project::create(folder, "round trip");
        project.setActiveDataset("train");
        project.setActiveModel("v3");
        project.setExcludedTrials("train", {"p001", "p017"});
        project.settings()["views"] = {{"ftplot", {{"window_s", 8}}}};
        project.save();
        // Another tool added a key: it survives our next save.
        std::ifstream in(folder / "project.json");
        nlohmann::json doc = nlohmann::json::parse(in);
        doc["added_by_other_tool"] = 42;
        writeText(folder / "project.json", doc.dump());

        Project reopened = Project::open(folder);
        QCOMPARE(reopened.activeDataset(), std::string("train"));
        QCOMPARE(reopened.activeModel(), std::string("v3"));
        QCOMPARE(reopened.excludedTrials("train"), (std::set<std::string>{"p001", "p017"}));
        QVERIFY(reopened.excludedTrials("other").empty());
        QCOMPARE(reopened.settings()["views"]["ftplot"]["window_s"].get<int>(), 8);
        QCOMPARE(reopened.modelFile("v3"), folder / "models" / "v3.json");
        reopened.save();
        std::ifstream again(folder / "project.json");
        QCOMPARE(nlohmann::json::parse(again)["added_by_other_tool"].get<int>(), 42);
    }

    void listsDatasetsAndModels() {
        QTemporaryDir dir;
        const fs::path folder = dir.path().toStdString();
        const Project project = Project::create(folder, "lists");
        snapid::Dataset dataset;
        dataset.name = "tiny";
        snapid::Trial trial;
        trial.id = "a1";
        trial.phases[snapid::Phase::Assembly].append(0.0, {});
        trial.phases[snapid::Phase::Assembly].append(0.01, {});
        dataset.trials.push_back(trial);
        project.saveDataset(dataset, "tiny");
        fs::create_directories(folder / "datasets" / "not-a-dataset");
        writeText(folder / "models" / "1.json", "{}");
        writeText(folder / "models" / "2.json", "{}");
        writeText(folder / "models" / "notes.txt", "");
        QCOMPARE(project.datasetNames(), std::vector<std::string>{"tiny"});
        QCOMPARE(project.modelVersions(), (std::vector<std::string>{"1", "2"}));
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, project.saveDataset(dataset, "../escape"));
    }

    void badProjectJsonNamesTheFileAndField_data() {
        QTest::addColumn<QString>("content");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << "{ name: " << "JSON syntax error";
        QTest::newRow("not an object") << "[1, 2]" << "project.json: document: expected an object, got array";
        QTest::newRow("no format") << R"({"version": 1, "name": "x"})" << "project.json: format: missing";
        QTest::newRow("wrong format") << R"({"format": "other", "version": 1, "name": "x"})" << "project.json: format: expected \"snapid-project\"";
        QTest::newRow("version type") << R"({"format": "snapid-project", "version": "1", "name": "x"})"
                                      << "project.json: version: expected an integer, got \"1\"";
        QTest::newRow("future version") << R"({"format": "snapid-project", "version": 7, "name": "x"})"
                                        << "project.json: version: version 7 is not supported";
        QTest::newRow("no name") << R"({"format": "snapid-project", "version": 1})" << "project.json: name: missing";
        QTest::newRow("name type") << R"({"format": "snapid-project", "version": 1, "name": 3})"
                                   << "project.json: name: expected a string, got 3";
        QTest::newRow("dataset path") << R"({"format": "snapid-project", "version": 1, "name": "x",
                                             "active_dataset": "../other"})"
                                      << "project.json: active_dataset: must be a folder name";
        QTest::newRow("excluded type") << R"({"format": "snapid-project", "version": 1, "name": "x",
                                              "excluded_trials": {"train": "p1"}})"
                                       << "project.json: excluded_trials.train: expected an array, got string";
        QTest::newRow("settings type") << R"({"format": "snapid-project", "version": 1, "name": "x",
                                              "settings": 5})"
                                       << "project.json: settings: expected an object, got number";
        // Deep nesting is refused before a value is built (nlohmann copies recurse per level).
        QTest::newRow("too deep") << R"({"format": "snapid-project", "version": 1, "name": "x", "x": )" +
                                         QString(100000, '[') + QString(100000, ']') + "}"
                                  << "project.json:1:125: JSON nesting deeper than 64 levels";
    }

    void badProjectJsonNamesTheFileAndField() {
        QFETCH(QString, content);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        const fs::path folder = dir.path().toStdString();
        writeText(folder / "project.json", content.toStdString());
        const QString error = openError(folder);
        QVERIFY2(error.contains(QString::fromStdString((folder / "project.json").string())), qPrintable(error));
        QVERIFY2(error.contains(expected), qPrintable(error));
    }

    void missingProjectSaysSo() {
        QTemporaryDir dir;
        const QString error = openError(dir.path().toStdString());
        QVERIFY2(error.contains(QStringLiteral("project.json")) && error.contains(QStringLiteral("cannot be read")),
                 qPrintable(error));
    }
};

QTEST_GUILESS_MAIN(TestProject)
#include "tst_project.moc"
