// SPDX-License-Identifier: Apache-2.0
// The core's messages in the Japanese Studio (CoreMessageText): every catalogue id has its Studio
// text; a safety refusal, a training warning, a field's reason, a size error, a missing file, a
// system error, a suggested outcome, an offset's reason and a saving error come in Japanese, the
// file, line and field kept.
#include "TranslationFixtures.h"

#include "CoreMessageText.h"
#include "LanguageSetting.h"
#include "StudioTranslations.h"
#include "TrainedGridProject.h"
#include "workflows/run/RunRecord.h"

#include "common/SafetyLimitText.h"
#include "cell/InsertionOutcome.h"
#include "cell/SafetyEnvelope.h"
#include "cell/SettingsJson.h"
#include "project/ModelRegistry.h"
#include "project/Project.h"
#include "method/Dataset.h"
#include "method/Error.h"
#include "method/JsonField.h"
#include "method/MessageCatalogue.h"
#include "method/ModelFormat.h"
#include "method/OffsetSuggestion.h"

#include <QDir>
#include <QtTest>

#include <cerrno>
#include <filesystem>
#include <fstream>

using snapid::studio::StudioTranslations;
using snapid::test::containsJapanese;

class TestStudioTranslationsMessages : public snapid::test::StudioTranslationsTestBase {
    Q_OBJECT
private slots:
    void initTestCase() { setUpSuite(QStringLiteral("tst_studio_translations_messages"), false); }
    void init() { resetSettings(); }

    void everyCoreMessageHasItsStudioText() {
        // A message added to the core's catalogue without its entry in CoreMessageText.cpp fails here.
        const QStringList problems = snapid::studio::coreMessageMapProblems();
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
    }

    void coreMessagesComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        using snapid::studio::coreMessageText;
        // A safety envelope refusal, nested: the limit by its name, the quantity in words.
        const snapid::cell::SafetyEnvelope envelope;
        snapid::cell::MoveRequest far;
        far.from = far.to = envelope.nominalStart();
        far.to.position_mm.x() += envelope.limits().workspaceX_mm + 5.0;
        const std::string refusal = envelope.check(far).reason;
        QCOMPARE(coreMessageText(refusal + " (recovery refused)"),
                 QStringLiteral("安全エンベロープ: %1: 公称開始姿勢からの目標 x は 15.000 mm で、制限値は 10.000 mm です（回復動作を拒否）")
                     .arg(snapid::widgets::safetyLimitName(QStringLiteral("workspaceX_mm"))));
        // A training warning as the model file keeps it.
        const QString warning = coreMessageText("phase assembly, node 0: 3 trials: 3 folds instead of 5");
        QVERIFY2(warning.contains(QStringLiteral("5 分割の代わりに 3 分割")), qPrintable(warning));
        // A dataset read error: the file and line kept, the problem in Japanese.
        QTemporaryDir dir;
        const std::string file = dir.filePath(QStringLiteral("assembly.csv")).toStdString();
        std::ofstream(file) << "t,fx,fy,fz,tx,ty,tz\n0,1,2,3,4,5,6\n0.01,1,2\n";
        try {
            snapid::readPhaseCsv(file);
            QFAIL("read a row of three columns");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(file) + QStringLiteral(":3: 7 列が必要ですが、3 列でした"));
        }
        // A bad project.json and a misspelt safety limit of a cell file: the file and field kept,
        // the problem in Japanese.
        const snapid::project::Project project = snapid::project::Project::create(dir.filePath(QStringLiteral("p")).toStdString(), "p");
        nlohmann::json doc = nlohmann::json::parse(std::ifstream(project.file()));
        doc["name"] = 5;
        std::ofstream(project.file()) << doc.dump();
        try {
            snapid::project::Project::open(project.folder());
            QFAIL("opened a project named 5");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), project.file().string() + ": name: expected a string, got 5");
            QCOMPARE(coreMessageText(e), QString::fromStdString(project.file().string()) +
                                             QStringLiteral(": name: 文字列が必要ですが、5 でした"));
        }
        try {
            const nlohmann::json limits = {{"workspaceX_mn", 10.0}};
            snapid::cell::safetyLimitsFromJson(snapid::JsonField(limits, "cell.json", "safety"), {}, false);
            QFAIL("read a misspelt safety limit");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QStringLiteral("cell.json: safety.workspaceX_mn: 不明なフィールドです（綴りの誤り？）"));
            const auto parsed = snapid::parseMessage(e.what()); // the round trip: id and arguments back
            QVERIFY(parsed && parsed->id == "json.field");
            QCOMPARE(snapid::formatMessage(parsed->id, parsed->args), std::string(e.what()));
        }
        // A run step, and a text the core never wrote: English as it came.
        snapid::cell::RecoveryStep step;
        step.description = "assembly tree: state 2 (uncertain)";
        step.kind = snapid::cell::RecoveryStepKind::Identify;
        QCOMPARE(snapid::studio::recoveryStepText(step), QStringLiteral("嵌合の決定木: 状態 2（不確か）"));
        QCOMPARE(coreMessageText("something else: 3 trials"), QStringLiteral("something else: 3 trials"));
        // Every catalogue message has its Japanese (lupdate and translations_complete see the rest).
        for (const snapid::MessageFormat& m : snapid::messageCatalogue()) {
            std::vector<std::string> args(size_t(snapid::messageArgumentCount(m.english)), "7");
            const QString text = coreMessageText(snapid::formatMessage(m.id, args));
            if (m.id != "data.fileLine" && m.id != "json.field") QVERIFY2(containsJapanese(text), qPrintable(text));
        }
    }

    void fieldReasonsAndSystemErrorsComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        using snapid::studio::coreMessageText;
        QTemporaryDir dir;
        // A bad project.json: the reason project.json's reader gives, in Japanese; the CLI's English kept.
        const snapid::project::Project project = snapid::project::Project::create(dir.filePath(QStringLiteral("p")).toStdString(), "p");
        nlohmann::json doc = nlohmann::json::parse(std::ifstream(project.file()));
        doc["name"] = "";
        std::ofstream(project.file()) << doc.dump();
        try {
            snapid::project::Project::open(project.folder());
            QFAIL("opened a project without a name");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), project.file().string() + ": name: must not be empty");
            QCOMPARE(coreMessageText(e), QString::fromStdString(project.file().string()) + QStringLiteral(": name: 空にはできません"));
        }
        doc["name"] = nlohmann::json::object();
        std::ofstream(project.file()) << doc.dump();
        try {
            snapid::project::Project::open(project.folder());
            QFAIL("opened a project named {}");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(project.file().string()) +
                                             QStringLiteral(": name: 文字列が必要ですが、オブジェクト でした"));
        }
        // An array of the wrong size (JsonField::requireSize): the items and the why translated too.
        const nlohmann::json two = nlohmann::json::array({1.0, 2.0});
        try {
            snapid::JsonField(two, "model.json", "mean").numbers(3, snapid::formatMessage("model.gridPoints", {"3"}));
            QFAIL("read 2 numbers for 3");
        } catch (const snapid::DataError& e) {
            QCOMPARE(std::string(e.what()), std::string("model.json: mean: expected 3 numbers (the phase grid has 3 points), got 2"));
            QCOMPARE(coreMessageText(e), QStringLiteral("model.json: mean: 数値 が 3 個必要ですが（フェーズのグリッドは 3 点です）、2 個でした"));
        }
        // A missing file: the system's text in Japanese; an error the catalogue does not know keeps it.
        const std::string missing = dir.filePath(QStringLiteral("missing.csv")).toStdString();
        try {
            snapid::readPhaseCsv(missing);
            QFAIL("read a missing file");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(missing) +
                                             QStringLiteral(": 開けません: そのようなファイルやディレクトリはありません"));
        }
        const std::string noProject = dir.filePath(QStringLiteral("none")).toStdString();
        try {
            snapid::project::Project::open(noProject);
            QFAIL("opened a folder without project.json");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(noProject) +
                                             QStringLiteral("/project.json: 読み込めません（SnapID のプロジェクトフォルダではない？）"));
        }
        try {
            snapid::loadModel(dir.filePath(QStringLiteral("model.json")).toStdString());
            QFAIL("loaded a missing model file");
        } catch (const snapid::DataError& e) {
            QVERIFY2(coreMessageText(e).endsWith(QStringLiteral(": モデルファイルを開けません")), e.what());
        }
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("busy")));
        std::ofstream(dir.filePath(QStringLiteral("busy/notes.txt")).toStdString()) << "mine\n";
        try {
            snapid::DatasetAppender(dir.filePath(QStringLiteral("busy")).toStdString(), snapid::Dataset{});
            QFAIL("made a dataset in a folder of other files");
        } catch (const snapid::DataError& e) {
            QVERIFY2(coreMessageText(e).startsWith(QStringLiteral("データセット ")) &&
                         coreMessageText(e).contains(QStringLiteral("フォルダが空ではなく、データセットでもありません（dataset.json がなく、\"notes.txt\" があります）")),
                     qPrintable(coreMessageText(e)));
        }
        const std::string crossDevice = snapid::formatMessage("data.cannotOpen", {"f.csv", snapid::systemErrorText(EXDEV)});
        QCOMPARE(coreMessageText(crossDevice),
                 QStringLiteral("f.csv: 開けません: ") + QString::fromStdString(snapid::systemErrorText(EXDEV)));
    }

    void suggestedOutcomesAndFileErrorsComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        using snapid::studio::coreMessageText;
        // The collection wizard's suggested outcome (CollectionRunPage shows it through coreMessageText).
        QCOMPARE(coreMessageText(snapid::formatMessage("outcome.virtualSeated")), QStringLiteral("仮想セル: 部品ははまっています"));
        QCOMPARE(coreMessageText(snapid::formatMessage("outcome.virtualNotSeated")), QStringLiteral("仮想セル: 部品ははまっていません"));
        // Suggest more on a dataset without offsets (the plan page shows the error).
        try {
            snapid::rankOffsets({}, {}, snapid::OffsetSuggestionSettings{});
            QFAIL("suggested offsets without any");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QStringLiteral("オフセットの提案: データセットにオフセット付きのラベル済み試行がありません"));
        }
        snapid::Profile jam;
        for (int i = 0; i <= 80; ++i) jam.append(0.01 * i, {0.0, 0.0, 2.0 * i, 0.0, 0.0, 0.0});
        const QString jamText = coreMessageText(snapid::cell::classifyInsertion(jam, {}).reason);
        QVERIFY2(containsJapanese(jamText) && jamText.contains(QLatin1String("142")), qPrintable(jamText));
        // A JSON syntax error: the file, line and column kept, the library's detail as a tail.
        try {
            snapid::parseJsonText("{\n  \"a\": x\n}", "f.json");
            QFAIL("parsed x");
        } catch (const snapid::DataError& e) {
            const QString text = coreMessageText(e);
            QVERIFY2(text.startsWith(QStringLiteral("f.json:2:8: JSON の構文エラーです（while parsing value")), qPrintable(text));
        }
        // A std::filesystem error: the path and the system's text, not the library's English.
        QTemporaryDir dir;
        std::ofstream(dir.filePath(QStringLiteral("plain")).toStdString()) << "a file\n";
        const std::string under = dir.filePath(QStringLiteral("plain/sub")).toStdString();
        try {
            std::filesystem::create_directories(under);
            QFAIL("made a folder under a file");
        } catch (const std::filesystem::filesystem_error& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(under) + QStringLiteral(" でファイルシステムのエラー: ディレクトリではありません"));
        }
        // A dataset's check before writing, and the run log's folder.
        snapid::Dataset dataset;
        dataset.trials.resize(1);
        dataset.trials[0].id = "t1";
        dataset.trials[0].state = 12;
        try {
            snapid::saveDataset(dataset, dir.filePath(QStringLiteral("out")).toStdString());
            QFAIL("saved state 12");
        } catch (const std::exception& e) {
            QVERIFY2(coreMessageText(e).endsWith(QStringLiteral(": 試行 trials[0]（\"t1\"）: 状態 12 は 1..9 の範囲外です")), qPrintable(coreMessageText(e)));
        }
        std::ofstream(dir.filePath(QStringLiteral("runs")).toStdString()) << "a file\n";
        snapid::studio::run::RunRecord run;
        run.id = QStringLiteral("r0001");
        run.started = QStringLiteral("2026-03-01T10:00:00Z");
        try {
            snapid::studio::run::writeRunLog(dir.path().toStdString(), run);
            QFAIL("wrote a run log into a file");
        } catch (const std::exception& e) {
            QCOMPARE(coreMessageText(e), QString::fromStdString(dir.filePath(QStringLiteral("runs")).toStdString()) +
                                             QStringLiteral(": 実行ログのフォルダを作成できません: ディレクトリではありません"));
        }
        // A broken run log among the project's runs: skipped, saying why in Japanese.
        QTemporaryDir project;
        QVERIFY(QDir(project.path()).mkpath(QStringLiteral("runs")));
        std::ofstream(project.filePath(QStringLiteral("runs/20260301T100000Z-r0001.json")).toStdString()) << "{\"id\": }\n";
        const auto logs = snapid::studio::run::readRunLogs(project.path().toStdString());
        QCOMPARE(logs.errors.size(), 1);
        QVERIFY2(logs.errors.front().contains(QStringLiteral("JSON の構文エラーです")), qPrintable(logs.errors.front()));
    }

    void offsetReasonsAndSavingErrorsComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        using snapid::studio::coreMessageText;
        const auto english = [](const QString& text) {
            for (const char* word : {"unsure", "margin", "wrong", "disagree", "boundary", "sparse", "not saved",
                                     "registry entry", "not valid"})
                if (text.contains(QLatin1String(word))) return true;
            return false;
        };
        // Why "Suggest more" proposes an offset: two unsure trials, the boundary alone, sparse coverage.
        snapid::TrialUncertainty wrong, torn, sure;
        wrong.id = "t1", wrong.offset = {1.0, 0.0}, wrong.margin = 1.0, wrong.wrong = true;
        torn.id = "t2", torn.offset = {1.0, 0.5}, torn.margin = 0.9, torn.disagree = true;
        sure.id = "t3", sure.offset = {-1.0, 0.0};
        const std::vector<std::pair<snapid::Offset, int>> labelled{{wrong.offset, 1}, {torn.offset, 1}, {sure.offset, 2}};
        QStringList reasons;
        for (const auto& s : snapid::rankOffsets({wrong, torn, sure}, labelled, snapid::OffsetSuggestionSettings{}))
            reasons << coreMessageText(s.reason);
        snapid::OffsetSuggestionSettings noBoundary;
        noBoundary.boundaryWeight = 0.0;
        sure.offset = {0.0, 0.0};
        sure.margin = 0.04; // too little to name the trial
        for (const auto& s : snapid::rankOffsets({sure}, {{sure.offset, 1}}, noBoundary)) reasons << coreMessageText(s.reason);
        QVERIFY2(reasons.filter(QStringLiteral("t1")).size() > 0 && reasons.filter(QStringLiteral("まばら")).size() > 0, qPrintable(reasons.join('\n')));
        for (const QString& reason : reasons) QVERIFY2(containsJapanese(reason) && !english(reason), qPrintable(reason));
        // A model that loadModel would refuse, and a note nlohmann cannot write.
        QTemporaryDir dir;
        const std::string file = dir.filePath(QStringLiteral("model.json")).toStdString();
        const auto savingError = [&](const snapid::Model& model) {
            try {
                snapid::saveModel(model, file);
            } catch (const snapid::DataError& e) {
                return coreMessageText(e);
            }
            return QStringLiteral("saved");
        };
        const QString refused = savingError(snapid::Model{});
        QVERIFY2(refused.startsWith(QString::fromStdString(file) + QStringLiteral(": 保存されませんでした: phases: ")) && !english(refused), qPrintable(refused));
        snapid::test::createTrainedGridProject(dir.filePath(QStringLiteral("p")).toStdString(), "ja3");
        snapid::Model model = snapid::loadModel(snapid::project::Project::open(dir.filePath(QStringLiteral("p")).toStdString()).modelFile("v1"));
        model.metadata.note = "caf\xe9";
        QCOMPARE(savingError(model), QString::fromStdString(file) + QStringLiteral(": 保存されませんでした: 有効な UTF-8 ではないテキストがあります（incomplete UTF-8 string; last byte: 0xE9）"));
        // The registry entry's note.
        snapid::project::RegistryEntry entry;
        entry.note = "bad \xff";
        entry.source = "trained";
        try {
            snapid::project::ModelRegistry(std::filesystem::path(dir.filePath(QStringLiteral("models")).toStdString())).deploy(model, entry);
            QFAIL("deployed a note that is not UTF-8");
        } catch (const snapid::DataError& e) {
            QCOMPARE(coreMessageText(e), QStringLiteral("モデルレジストリの項目: note: 有効な UTF-8 のテキストではありません"));
        }
    }
};

QTEST_MAIN(TestStudioTranslationsMessages)
#include "tst_studio_translations_messages.moc"
