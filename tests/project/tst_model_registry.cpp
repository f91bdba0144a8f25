// SPDX-License-Identifier: Apache-2.0
// The model registry: versions, rollback, entries, the acceptance gate, validation, bad files,
// crashes in the middle of a deploy and deploys at the same time.
#include "SyntheticData.h"

#include "project/AcceptanceGate.h"
#include "project/ModelRegistry.h"
#include "project/ModelValidation.h"
#include "project/Project.h"

#include "method/Error.h"
#include "method/ModelFormat.h"
#include "method/Trainer.h"

#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <csignal>
#include <fstream>
#include <set>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

using namespace snapid::project;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
}

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

template <typename F>
QString errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

snapid::testing::SyntheticSpec smallSpec(uint64_t seed) {
    snapid::testing::SyntheticSpec spec;
    spec.trialsPerState = 6;
    spec.probing = false;
    spec.seed = seed;
    return spec;
}

snapid::TrainingSettings fastSettings() {
    snapid::TrainingSettings settings;
    settings.folds = 3;
    settings.fpca.components = 2;
    return settings;
}

RegistryEntry noted(const std::string& note, const std::string& source = "trained") {
    RegistryEntry info;
    info.note = note;
    info.source = source;
    return info;
}

/// A pid no process has (for a temporary "left by a crashed process").
pid_t deadPid() {
    for (pid_t pid = 4000000; pid > 1000; --pid)
        if (::kill(pid, 0) != 0 && errno == ESRCH) return pid;
    return 0;
}

void throwAt(const char* step, const char* where) {
    if (std::string(step) == where) throw std::runtime_error(std::string("simulated crash at ") + step);
}
void crashWhenWritten(const char* step) { throwAt(step, "written"); }
void crashWhenRenamed(const char* step) { throwAt(step, "renamed"); }

} // namespace

class TestModelRegistry : public QObject {
    Q_OBJECT
    snapid::Dataset _train;
    snapid::Dataset _valid;
    snapid::Model _model;

    Project makeProject(QTemporaryDir& dir) {
        return Project::create(fs::path(dir.path().toStdString()) / "project", "registry test");
    }

private slots:
    void initTestCase() {
        _train = snapid::testing::syntheticDataset(smallSpec(7));
        _train.name = "train";
        _valid = snapid::testing::syntheticDataset(smallSpec(99));
        _valid.name = "valid";
        _model = snapid::trainModel(_train, fastSettings());
    }

    void deployGivesOneThenTwoAndRollbackRestoresOne() {
        QTemporaryDir dir;
        const Project project = makeProject(dir);
        ModelRegistry registry(project);
        QVERIFY(!registry.activeVersion());
        QVERIFY(registry.entries().empty());
        QCOMPARE(project.activeModel(), std::string());

        QCOMPARE(registry.deploy(_model, noted("first")), 1);
        QCOMPARE(registry.deploy(_model, noted("second, from the tree editor", "edited")), 2);
        QCOMPARE(registry.activeVersion(), std::optional<int>(2));
        QCOMPARE(project.activeModel(), std::string("v0002")); // read live, not cached at open
        QCOMPARE(project.modelFile(project.activeModel()), project.modelsFolder() / "v0002" / "model.json");
        QVERIFY(fs::exists(project.modelsFolder() / "v0002" / "entry.json"));

        registry.activate(1);
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
        QCOMPARE(Project::open(project.folder()).activeModel(), std::string("v0001"));
        QCOMPARE(snapid::modelToJson(snapid::loadModel(project.modelFile("v0001"))), snapid::modelToJson(_model));

        const auto history = registry.history();
        QCOMPARE(int(history.size()), 3);
        QCOMPARE(history[2].action, std::string("activate"));
        QCOMPARE(history[2].version, 1);
        QCOMPARE(project.modelVersions(), (std::vector<std::string>{"v0001", "v0002"}));

        // Only existing versions can be activated; the registry stays as it was.
        const QString error = errorOf([&] { registry.activate(7); });
        QVERIFY2(error.contains("v0007"), qPrintable(error));
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
    }

    void entriesKeepSettingsDigestNoteAndReport() {
        QTemporaryDir dir;
        ModelRegistry registry(makeProject(dir));
        RegistryEntry info = noted("tuned C");
        info.report = {{"method", "by hand"}, {"success_rate", 0.9}};
        registry.deploy(_model, info);
        registry.deploy(_model, noted("imported one", "imported"));
        const auto entries = registry.entries();
        QCOMPARE(int(entries.size()), 2);
        QCOMPARE(entries[0].version, 1);
        QCOMPARE(entries[0].note, std::string("tuned C"));
        QCOMPARE(entries[0].source, std::string("trained"));
        QCOMPARE(entries[0].datasetDigest, snapid::datasetDigest(_train)); // from the model's metadata
        QCOMPARE(entries[0].settings, snapid::modelToJson(_model).at("settings"));
        QCOMPARE(entries[0].settings.at("folds").get<int>(), 3);
        QCOMPARE(entries[0].report.at("success_rate").get<double>(), 0.9);
        QVERIFY(!entries[0].deployedAt.empty() && entries[0].deployedAt.back() == 'Z');
        QCOMPARE(entries[1].source, std::string("imported"));
        QVERIFY(entries[1].report.is_null());
        QCOMPARE(registry.entry(2).note, std::string("imported one"));
        // The note is the one field edited after a deploy; nothing else changes.
        registry.setNote(1, "tuned C, rolled out to line 2");
        QCOMPARE(registry.entry(1).note, std::string("tuned C, rolled out to line 2"));
        QCOMPARE(registry.entry(1).settings, entries[0].settings);
        QCOMPARE(registry.entry(1).deployedAt, entries[0].deployedAt);
        QVERIFY_THROWS_EXCEPTION(snapid::DataError, registry.setNote(5, "no such version"));
    }

    void aBadModelIsRefusedBeforeAnythingIsWritten() {
        QTemporaryDir dir;
        const Project project = makeProject(dir);
        ModelRegistry registry(project);
        snapid::Model broken = _model;
        broken.phases.clear();
        QString error = errorOf([&] { registry.deploy(broken, noted("broken")); });
        QVERIFY2(error.contains("phases"), qPrintable(error));
        error = errorOf([&] { registry.deploy(_model, noted("x", "downloaded")); });
        QVERIFY2(error.contains("model registry entry: source: \"downloaded\" is not trained"), qPrintable(error));
        error = errorOf([&] { registry.deploy(_model, noted("bad \xff utf-8")); });
        QVERIFY2(error.contains("model registry entry: note: not valid UTF-8"), qPrintable(error));
        QVERIFY(registry.versions().empty());
        QVERIFY(!fs::exists(registry.registryFile()));
    }

    void theGateGivesReasonsNamingTheRateAndTheNode() {
        ModelValidation validation;
        validation.method = "5-fold cross-validation";
        validation.report.rates.trials = 10;
        validation.report.rates.combinedCorrect = 7;
        validation.successRate = 0.7;
        validation.nodeAccuracies = {{"assembly node 0", 0.95}, {"assembly node 2", 0.55}};
        GateVerdict verdict = checkGate(validation, AcceptanceGate{0.80, 0.60});
        QVERIFY(!verdict.passed);
        QCOMPARE(int(verdict.reasons.size()), 2);
        QVERIFY(QString::fromStdString(verdict.reasons[0]).contains("validation success 70.0 %"));
        QVERIFY(QString::fromStdString(verdict.reasons[0]).contains("80.0 %"));
        QVERIFY(QString::fromStdString(verdict.reasons[1]).startsWith("assembly node 2"));
        QVERIFY(QString::fromStdString(verdict.reasons[1]).contains("55.0 %"));
        verdict = checkGate(validation, AcceptanceGate{0.70, 0.50});
        QVERIFY(verdict.passed);
        QVERIFY(verdict.reasons.empty());
        const auto report = validationReportJson(validation, AcceptanceGate{0.70, 0.50}, verdict);
        QCOMPARE(report.at("gate").at("passed").get<bool>(), true);
        QCOMPARE(report.at("node_accuracies").size(), size_t(2));
        // Nothing validated never passes.
        QVERIFY(!checkGate(ModelValidation{}, AcceptanceGate{0.0, 0.0}).passed);
    }

    void validatesOnAValidationDataset() {
        const ModelValidation validation = validateModel(_model, _train, &_valid, fastSettings());
        QCOMPARE(validation.method, std::string("validation dataset 'valid'"));
        QCOMPARE(validation.report.rates.trials, int(_valid.trials.size()));
        QCOMPARE(validation.successRate, validation.report.rates.combinedRate());
        QVERIFY2(validation.successRate > 0.5, qPrintable(QString::number(validation.successRate)));
        const auto internal = _model.phases.front().tree.internalNodes();
        QCOMPARE(validation.nodeAccuracies.size(), internal.size());
        QCOMPARE(validation.nodeAccuracies.front().first, std::string("assembly node 0"));
        QCOMPARE(validation.nodeAccuracies.front().second, internal.front()->looAccuracy);
        // A gate above what the model does fails, naming the weakest node.
        const GateVerdict verdict = checkGate(validation, AcceptanceGate{1.01, 1.01});
        QVERIFY(!verdict.passed);
        QCOMPARE(verdict.reasons.size(), 1 + validation.nodeAccuracies.size());
    }

    void crossValidatesByTrialWithoutAValidationDataset() {
        std::vector<int> foldsSeen;
        std::atomic<int> progressCalls{0};
        snapid::TrainingControl control;
        control.onProgress = [&](const snapid::TrainingProgress&) { ++progressCalls; };
        ValidationOptions options;
        options.onFold = [&](int fold, int folds) {
            QCOMPARE(folds, 3);
            foldsSeen.push_back(fold);
        };
        const ModelValidation validation = validateModel(_model, _train, nullptr, fastSettings(), control, options);
        QCOMPARE(validation.method, std::string("3-fold cross-validation"));
        QCOMPARE(foldsSeen, (std::vector<int>{0, 1, 2}));
        QVERIFY(progressCalls > 0);
        // Every labelled trial decided once, held out, in the dataset's order.
        QCOMPARE(int(validation.report.trials.size()), int(_train.trials.size()));
        for (size_t i = 0; i < _train.trials.size(); ++i)
            QCOMPARE(validation.report.trials[i].id, _train.trials[i].id);
        QCOMPARE(validation.report.rates.trials, int(_train.trials.size()));
        QVERIFY2(validation.successRate > 0.4, qPrintable(QString::number(validation.successRate)));
        QVERIFY(!validation.nodeAccuracies.empty());
    }

    void crossValidationCancels() {
        std::atomic<bool> cancel{true};
        snapid::TrainingControl control;
        control.cancel = &cancel;
        QVERIFY_THROWS_EXCEPTION(snapid::Cancelled, validateModel(_model, _train, nullptr, fastSettings(), control));
    }

    void aCorruptEntryNamesTheFileAndField() {
        QTemporaryDir dir;
        ModelRegistry registry(makeProject(dir));
        registry.deploy(_model, noted("one"));
        const fs::path entry = registry.versionFolder(1) / "entry.json";
        nlohmann::json doc = nlohmann::json::parse(readText(entry));
        doc["source"] = 5;
        writeText(entry, doc.dump());
        QString error = errorOf([&] { registry.entries(); });
        QVERIFY2(error.contains(QString::fromStdString(entry.string())) && error.contains("entry.json: source: expected a string, got 5"), qPrintable(error));
        doc["source"] = "trained";
        doc["version"] = 4;
        writeText(entry, doc.dump());
        error = errorOf([&] { registry.entries(); });
        QVERIFY2(error.contains("entry.json: version:") && error.contains("v0001"), qPrintable(error));
        doc["version"] = 1;
        doc["report"] = {{"success_rate", "high"}};
        writeText(entry, doc.dump());
        error = errorOf([&] { registry.entries(); }); // the CLI's list and the Studio's both read it so
        QVERIFY2(error.contains(QString::fromStdString(entry.string()) + ": report.success_rate: expected a number, got \"high\""),
                 qPrintable(error));
        doc["report"] = {{"success_rate", 0.9}, {"method", "by hand"}};
        writeText(entry, doc.dump());
        const auto summary = snapid::project::reportSummary(registry.entry(1).report, entry.string());
        QCOMPARE(summary.successRate.value_or(-1.0), 0.9);
        QCOMPARE(summary.method.value_or(""), std::string("by hand"));
        writeText(entry, "{\"format\": ");
        error = errorOf([&] { registry.entry(1); });
        QVERIFY2(error.contains(QString::fromStdString(entry.string()) + ":1:"), qPrintable(error));
    }

    void aCorruptRegistryNamesTheFileAndField() {
        QTemporaryDir dir;
        const Project project = makeProject(dir);
        ModelRegistry registry(project);
        registry.deploy(_model, noted("one"));
        const fs::path file = registry.registryFile();
        nlohmann::json doc = nlohmann::json::parse(readText(file));
        doc["active_version"] = "two";
        writeText(file, doc.dump());
        QString error = errorOf([&] { registry.activeVersion(); });
        QVERIFY2(error.contains(QString::fromStdString(file.string())) && error.contains("registry.json: active_version:"),
                 qPrintable(error));
        // A writer reports it too, instead of overwriting the registry's history.
        error = errorOf([&] { registry.deploy(_model, noted("two")); });
        QVERIFY2(error.contains("registry.json: active_version:"), qPrintable(error));
        QCOMPARE(registry.versions(), std::vector<int>{1});
        doc["active_version"] = 9;
        writeText(file, doc.dump());
        error = errorOf([&] { registry.activeVersion(); });
        QVERIFY2(error.contains("registry.json: active_version:") && error.contains("v0009"), qPrintable(error));
        doc["active_version"] = 1;
        doc["history"] = {{{"version", 1}, {"at", "x"}, {"action", "dance"}}};
        writeText(file, doc.dump());
        error = errorOf([&] { registry.history(); });
        QVERIFY2(error.contains("registry.json: history[0].action:"), qPrintable(error));
        // The project never throws for it: the Studio still opens.
        QCOMPARE(project.activeModel(), std::string());
        // The fuzz regression input nesting past the JSON depth limit: refused naming the position.
        fs::copy_file(SNAPID_FUZZ_REGRESSIONS "/json/deep-65.json", file, fs::copy_options::overwrite_existing);
        error = errorOf([&] { registry.activeVersion(); });
        QCOMPARE(error, QString::fromStdString(file.string()) + ":1:82: JSON nesting deeper than 64 levels");
    }

    void aCrashMidDeployLeavesThePreviousVersion() {
        QTemporaryDir dir;
        const Project project = makeProject(dir);
        ModelRegistry registry(project);
        QCOMPARE(registry.deploy(_model, noted("one")), 1);

        // A process killed while writing version 2: its temporary folder is left behind.
        const pid_t dead = deadPid();
        QVERIFY(dead > 0);
        const fs::path leftover = registry.folder() / (".v0002.snapid-tmp-" + std::to_string(dead) + "-0-0badf00d");
        fs::create_directory(leftover);
        writeText(leftover / "model.json", "{\"format\": \"snapid-mo");
        QCOMPARE(registry.versions(), std::vector<int>{1});
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));
        QCOMPARE(project.activeModel(), std::string("v0001"));
        QCOMPARE(project.modelVersions(), std::vector<std::string>{"v0001"});

        // In-process crashes at each step: before the rename nothing appears; after it the
        // version exists but the registry still points at the previous one.
        snapid::project::detail::setDeployStepHookForTesting(crashWhenWritten);
        QVERIFY(!errorOf([&] { registry.deploy(_model, noted("lost")); }).isEmpty());
        QCOMPARE(registry.versions(), std::vector<int>{1});
        snapid::project::detail::setDeployStepHookForTesting(crashWhenRenamed);
        QVERIFY(!errorOf([&] { registry.deploy(_model, noted("not activated")); }).isEmpty());
        snapid::project::detail::setDeployStepHookForTesting(nullptr);
        QCOMPARE(registry.versions(), (std::vector<int>{1, 2}));
        QCOMPARE(registry.activeVersion(), std::optional<int>(1));

        // The next deploy works, takes a fresh number and cleans the dead process's leftover.
        QCOMPARE(registry.deploy(_model, noted("after the crash")), 3);
        QCOMPARE(registry.activeVersion(), std::optional<int>(3));
        // A number once deployed is never given again, even when its folder was removed by hand.
        registry.activate(1);
        fs::remove_all(registry.versionFolder(3));
        QCOMPARE(registry.deploy(_model, noted("after a removal")), 4);
        QVERIFY(!fs::exists(leftover));
        for (const auto& item : fs::directory_iterator(registry.folder()))
            QVERIFY2(item.path().filename().string().find("snapid-tmp") == std::string::npos,
                     item.path().c_str());
    }

    void concurrentDeploysGetDistinctVersions() {
        QTemporaryDir dir;
        const Project project = makeProject(dir);
        constexpr int kPerWriter = 3;
        // Two child processes and two threads of this one, all at once.
        std::vector<pid_t> children;
        for (int c = 0; c < 2; ++c) {
            const pid_t pid = ::fork();
            QVERIFY(pid >= 0);
            if (pid == 0) {
                int failures = 0;
                for (int i = 0; i < kPerWriter; ++i) {
                    try {
                        ModelRegistry(project.modelsFolder()).deploy(_model, noted("process " + std::to_string(c)));
                    } catch (...) {
                        ++failures;
                    }
                }
                ::_exit(failures);
            }
            children.push_back(pid);
        }
        std::atomic<int> threadFailures{0};
        std::vector<std::thread> threads;
        for (int t = 0; t < 2; ++t)
            threads.emplace_back([&, t] {
                for (int i = 0; i < kPerWriter; ++i) {
                    try {
                        ModelRegistry(project).deploy(_model, noted("thread " + std::to_string(t)));
                    } catch (...) {
                        ++threadFailures;
                    }
                }
            });
        for (auto& thread : threads) thread.join();
        for (pid_t pid : children) {
            int status = 0;
            QCOMPARE(::waitpid(pid, &status, 0), pid);
            QVERIFY(WIFEXITED(status));
            QCOMPARE(WEXITSTATUS(status), 0);
        }
        QCOMPARE(threadFailures.load(), 0);
        ModelRegistry registry(project);
        std::vector<int> expected;
        for (int v = 1; v <= 4 * kPerWriter; ++v) expected.push_back(v);
        QCOMPARE(registry.versions(), expected);
        const auto history = registry.history();
        QCOMPARE(int(history.size()), 4 * kPerWriter); // no deploy lost its registry.json update
        std::set<int> deployed;
        for (const auto& e : history) deployed.insert(e.version);
        QCOMPARE(int(deployed.size()), 4 * kPerWriter);
        QCOMPARE(registry.activeVersion(), std::optional<int>(history.back().version));
        for (const RegistryEntry& e : registry.entries()) QVERIFY(!e.note.empty());
    }

    void anOldProjectWithModelFilesKeepsLoading() {
        QTemporaryDir dir;
        Project project = makeProject(dir);
        // Before the registry: models/<name>.json and project.json's active_model.
        snapid::saveModel(_model, project.modelFile("v1"));
        project.setActiveModel("v1");
        project.save();
        Project reopened = Project::open(project.folder());
        QCOMPARE(reopened.activeModel(), std::string("v1"));
        QCOMPARE(reopened.modelFile(reopened.activeModel()), project.modelsFolder() / "v1.json");
        QCOMPARE(snapid::loadModel(reopened.modelFile(reopened.activeModel())).metadata.trialCount,
                 _model.metadata.trialCount);
        QCOMPARE(reopened.modelVersions(), std::vector<std::string>{"v1"});

        // The first deploy starts the registry, which is the truth from then on; the old file stays.
        ModelRegistry registry(reopened);
        QCOMPARE(registry.deploy(_model, noted("first in the registry")), 1);
        QCOMPARE(reopened.activeModel(), std::string("v0001"));
        QCOMPARE(reopened.modelVersions(), (std::vector<std::string>{"v0001", "v1"}));
        QVERIFY(fs::exists(reopened.modelFile("v1")));
        reopened.save();
        const auto doc = nlohmann::json::parse(readText(reopened.file()));
        QCOMPARE(doc.at("active_model").get<std::string>(), std::string("v0001")); // a copy for readers
        QCOMPARE(Project::open(project.folder()).activeModel(), std::string("v0001"));
    }

    void versionNames() {
        QCOMPARE(ModelRegistry::versionName(2), std::string("v0002"));
        QCOMPARE(ModelRegistry::versionName(12345), std::string("v12345"));
        QCOMPARE(ModelRegistry::parseVersion("v0002"), std::optional<int>(2));
        QCOMPARE(ModelRegistry::parseVersion("v2"), std::optional<int>(2));
        QCOMPARE(ModelRegistry::parseVersion("2"), std::optional<int>(2));
        QVERIFY(!ModelRegistry::parseVersion("v0"));
        QVERIFY(!ModelRegistry::parseVersion("two"));
        QVERIFY(!ModelRegistry::parseVersion("v2b"));
        QVERIFY(!ModelRegistry::parseVersion(""));
    }
};

QTEST_GUILESS_MAIN(TestModelRegistry)
#include "tst_model_registry.moc"
