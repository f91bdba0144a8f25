// SPDX-License-Identifier: Apache-2.0
// The Studio in Japanese: with `ui/language` = ja (and with the system locale Japanese, which
// ctest sets for this suite) the main menus and the collection wizard's pages and buttons show
// the shipped Japanese; with `en` they stay English; View ▸ Language stores the choice for the
// next start; --language overrides it for one run; a plan's steps, the limit names, --help, the
// core's messages (CoreMessageText: a field's reason, a size error, a missing file) and the log
// lines (the "Language ..." line too) come in Japanese too.
#include "GuiTestBase.h"

#include "CoreMessageText.h"
#include "LanguageSetting.h"
#include "MainWindow.h"
#include "MessageLog.h"
#include "StudioCommandLine.h"
#include "StudioTranslations.h"
#include "TrainedGridProject.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/run/RunPanel.h"
#include "workflows/run/RunRecord.h"

#include "common/MotionPlanText.h"
#include "common/SafetyLimitText.h"
#include "CellSession.h"
#include "cell/InsertionOutcome.h"
#include "cell/VirtualCell.h"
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
#include "method/RecoveryPlanner.h"

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QDirIterator>
#include <QLibraryInfo>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QtTest>

#include <cerrno>
#include <fstream>

#include <memory>

using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::studio::StudioTranslations;

namespace {

bool containsJapanese(const QString& text) {
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        if ((u >= 0x3040 && u <= 0x30ff) || (u >= 0x4e00 && u <= 0x9fff)) return true; // kana, CJK ideographs
    }
    return false;
}

QStringList menuTitles(const MainWindow& window) {
    QStringList titles;
    for (const QAction* action : window.menuBar()->actions())
        if (action->menu()) titles << action->menu()->title();
    return titles;
}

/// With SNAPID_SCREENSHOT_DIR set, the Japanese window and wizard are saved there (to look at;
/// a font with Japanese glyphs must be installed for them to show text).
void screenshot(QWidget* widget, const char* name) {
    const QString folder = qEnvironmentVariable("SNAPID_SCREENSHOT_DIR");
    if (folder.isEmpty()) return;
    QTest::qWait(300); // let the layout settle
    widget->grab().save(folder + QLatin1Char('/') + QLatin1String(name));
}

bool loadedCatalogue(const QStringList& files, const QString& name) {
    for (const QString& file : files)
        if (file.endsWith(name)) return true;
    return false;
}

} // namespace

class TestStudioTranslations : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_translations"));
        QVERIFY(_projectDir.isValid());
        writeProjectWithDataset(_projectDir.path(), QStringLiteral("i18n"));
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Ok);
    }

    void japaneseIsShipped() {
        const QStringList languages = StudioTranslations::availableLanguages();
        QVERIFY2(languages.contains(QStringLiteral("ja")), qPrintable(languages.join(QLatin1Char(' '))));
        QVERIFY(languages.contains(QStringLiteral("en")));
    }

    void japaneseSettingShowsJapaneseMenusAndWizard() {
        QSettings().setValue(QLatin1String(snapid::studio::kLanguageSettingKey), QStringLiteral("ja"));
        StudioTranslations translations;
        const QStringList loaded =
            translations.install(snapid::studio::localeForLanguage(snapid::studio::storedLanguage()));
        QVERIFY2(loadedCatalogue(loaded, QStringLiteral("snapid_studio_ja.qm")), qPrintable(loaded.join(' ')));
        QVERIFY2(loadedCatalogue(loaded, QStringLiteral("snapid_widgets_ja.qm")), qPrintable(loaded.join(' ')));

        auto window = openWindow();
        const QStringList titles = menuTitles(*window);
        QVERIFY2(titles.size() >= 6, qPrintable(titles.join(' ')));
        for (const QString& title : titles) QVERIFY2(containsJapanese(title), qPrintable(title));
        // The shipped translations themselves, accelerators kept.
        QVERIFY(titles.contains(QStringLiteral("ファイル(&F)")));
        QVERIFY(titles.contains(QStringLiteral("表示(&V)")));
        QVERIFY(titles.contains(QStringLiteral("セル(&C)")));
        QVERIFY(titles.contains(QStringLiteral("モデル(&M)")));
        QCOMPARE(window->findChild<QMenu*>(QStringLiteral("languageMenu"))->title(), QStringLiteral("言語(&L)"));

        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        screenshot(window.get(), "studio-window-ja.png");
        screenshot(wizard, "studio-collection-plan-ja.png");
        QCOMPARE(wizard->page(CollectionWizard::PlanPageId)->title(), QStringLiteral("計画"));
        QCOMPARE(wizard->page(CollectionWizard::CellCheckPageId)->title(), QStringLiteral("セルの確認"));
        QCOMPARE(wizard->page(CollectionWizard::RunPageId)->title(), QStringLiteral("実行"));
        QCOMPARE(wizard->page(CollectionWizard::SummaryPageId)->title(), QStringLiteral("概要"));
        for (int id : wizard->pageIds()) QVERIFY(containsJapanese(wizard->page(id)->subTitle()));
        QCOMPARE(wizard->page(CollectionWizard::CellCheckPageId)->buttonText(QWizard::CommitButton),
                 QStringLiteral("キャンペーンを開始"));
        // Next / Cancel are Qt's own strings: Japanese when Qt's translation is installed
        // (qt6-translations-l10n, installer/install-deps.sh).
        if (loadedCatalogue(loaded, QStringLiteral("qtbase_ja.qm"))) {
            QVERIFY2(containsJapanese(wizard->button(QWizard::NextButton)->text()),
                     qPrintable(wizard->button(QWizard::NextButton)->text()));
            QVERIFY2(containsJapanese(wizard->button(QWizard::CancelButton)->text()),
                     qPrintable(wizard->button(QWizard::CancelButton)->text()));
        } else {
            QVERIFY2(!QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + "/qtbase_ja.qm"),
                     "qtbase_ja.qm exists but was not loaded");
            qWarning("qtbase_ja.qm is not installed (qt6-translations-l10n): Qt's own buttons stay English");
        }
        wizard->reject();
    }

    void englishSettingKeepsEnglishOnAJapaneseSystem() {
        QSettings().setValue(QLatin1String(snapid::studio::kLanguageSettingKey), QStringLiteral("en"));
        StudioTranslations translations;
        const QStringList loaded =
            translations.install(snapid::studio::localeForLanguage(snapid::studio::storedLanguage()));
        QVERIFY2(loaded.isEmpty(), qPrintable(loaded.join(' ')));

        auto window = openWindow();
        const QStringList titles = menuTitles(*window);
        QVERIFY(titles.contains(QStringLiteral("&File")));
        QVERIFY(titles.contains(QStringLiteral("&Cell")));
        for (const QString& title : titles) QVERIFY2(!containsJapanese(title), qPrintable(title));
        CollectionWizard* wizard = openWizard(*window);
        QVERIFY(wizard);
        QCOMPARE(wizard->page(CollectionWizard::PlanPageId)->title(), QStringLiteral("Plan"));
        QCOMPARE(wizard->button(QWizard::CancelButton)->text(), QStringLiteral("Cancel"));
        wizard->reject();
        // In English a core message is the core's own line, limit key and all (as the CLI prints it).
        const std::string refusal = snapid::cell::SafetyEnvelope().checkRetries(99).reason;
        QCOMPARE(snapid::studio::coreMessageText(refusal), QString::fromStdString(refusal));
        QVERIFY(snapid::studio::coreMessageText(refusal).contains(QLatin1String("maxRetries")));
    }

    void systemChoiceFollowsTheSystemLocale() {
        if (QLocale::system().language() != QLocale::Japanese)
            QSKIP("the system locale is not Japanese (ctest sets LANG=ja_JP.UTF-8 for this suite)");
        QCOMPARE(snapid::studio::storedLanguage(), QStringLiteral("system")); // unset
        StudioTranslations translations;
        const QStringList loaded =
            translations.install(snapid::studio::localeForLanguage(snapid::studio::storedLanguage()));
        QVERIFY2(loadedCatalogue(loaded, QStringLiteral("snapid_studio_ja.qm")), qPrintable(loaded.join(' ')));
        auto window = openWindow();
        QVERIFY(menuTitles(*window).contains(QStringLiteral("ファイル(&F)")));
    }

    void languageMenuStoresTheChoiceForTheNextStart() {
        QSettings().setValue(QLatin1String(snapid::studio::kLanguageSettingKey), QStringLiteral("ja"));
        StudioTranslations translations;
        translations.install(QLocale(QStringLiteral("ja")));
        auto window = openWindow();
        auto* menu = window->findChild<QMenu*>(QStringLiteral("languageMenu"));
        QVERIFY(menu);
        QVERIFY(window->findChild<QAction*>(QStringLiteral("language_ja"))->isChecked());
        QAction* english = window->findChild<QAction*>(QStringLiteral("language_en"));
        QVERIFY(english);
        QCOMPARE(english->text(), QStringLiteral("English"));
        QCOMPARE(window->findChild<QAction*>(QStringLiteral("language_ja"))->text(), QStringLiteral("日本語"));

        english->trigger();
        QVERIFY(dialogs().waitForDialog());
        QCOMPARE(QSettings().value(QLatin1String(snapid::studio::kLanguageSettingKey)).toString(), QStringLiteral("en"));
        QVERIFY2(dialogs().seen().front().text.contains(QStringLiteral("次回起動時")),
                 qPrintable(dialogs().seen().front().text));
        // The running window keeps its language until the restart.
        QVERIFY(menuTitles(*window).contains(QStringLiteral("ファイル(&F)")));

        window->findChild<QAction*>(QStringLiteral("language_system"))->trigger();
        QCOMPARE(snapid::studio::storedLanguage(), QStringLiteral("system"));
    }

    void runTextsLimitNamesAndHelpAreJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        // A recovery plan's steps (core writes them in English for the logs).
        const QStringList steps = snapid::widgets::motionPlanText(snapid::planRecovery(2, 4.85, snapid::RecoverySettings{}));
        QCOMPARE(steps.size(), 3);
        for (const QString& step : steps) QVERIFY2(containsJapanese(step), qPrintable(step));
        QCOMPARE(steps.front(), QStringLiteral("-z 方向に 4.85 mm 退避して開始高さに戻る"));
        // The safety limits by name, not by key.
        QCOMPARE(snapid::widgets::safetyLimitName(QStringLiteral("abortForce_N")), QStringLiteral("中断する力 |F|"));
        QCOMPARE(snapid::widgets::safetyLimitName(QStringLiteral("backOff_mm")), QStringLiteral("中断後の退避距離"));
        // --help.
        const auto help = snapid::studio::parseStudioCommandLine({QStringLiteral("snapid-studio"), QStringLiteral("--help")});
        QVERIFY(help.exitNow);
        QVERIFY2(help.output.contains(QStringLiteral("プロジェクトフォルダ DIR を開きます")), qPrintable(help.output));
    }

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

    void theLanguageLineIsLoggedInTheLanguageInstalled() {
        snapid::studio::MessageLog log;
        StudioTranslations translations;
        const auto languageLines = [&] {
            QStringList lines;
            for (const auto& entry : log.entries())
                if (entry.category == QLatin1String("snapid.studio.translations")) lines << entry.text;
            return lines;
        };
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        QVERIFY(QTest::qWaitFor([&] { return languageLines().size() == 1; }));
        QVERIFY2(languageLines().front().startsWith(QStringLiteral("言語 ja")), qPrintable(languageLines().front()));
        QVERIFY(languageLines().front().contains(QLatin1String("snapid_studio_ja.qm")));
        translations.install(QLocale(QStringLiteral("en")));
        QVERIFY(QTest::qWaitFor([&] { return languageLines().size() == 2; }));
        QVERIFY2(languageLines().back().startsWith(QStringLiteral("Language en")), qPrintable(languageLines().back()));
    }

    void studioLogLinesComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        auto window = openWindow();
        QVERIFY(window);
        const auto logged = [&](const QString& text) {
            for (const auto& entry : window->messageLog().entries())
                if (entry.text.contains(text)) return true;
            return false;
        };
        QVERIFY2(QTest::qWaitFor([&] { return logged(QStringLiteral("仮想セル")); }), "no Japanese cell line in the log");
        QVERIFY(QTest::qWaitFor([&] { return logged(QStringLiteral("を起動しました")); }));
        for (const auto& entry : window->messageLog().entries())
            QVERIFY2(!entry.text.startsWith(QLatin1String("Cell: ")) && !entry.text.contains(QLatin1String(" started")),
                     qPrintable(entry.text));
    }

    void aDatasetReadErrorIsReportedInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        QTemporaryDir dir;
        writeProjectWithDataset(dir.path(), QStringLiteral("broken"));
        QDirIterator csv(dir.path(), {QStringLiteral("*_assembly.csv")}, QDir::Files, QDirIterator::Subdirectories);
        QVERIFY(csv.hasNext());
        QFile file(csv.next()); // one trial's phase CSV gets a row of three columns
        QVERIFY2(file.open(QIODevice::Append), qPrintable(file.fileName()));
        file.write("0.5,1,2\n");
        file.close();
        snapid::studio::StudioOptions options;
        MainWindow window(options);
        window.setInteractive(false);
        window.openProject(dir.path());
        const auto reported = [&] {
            for (const auto& entry : window.messageLog().entries())
                if (entry.text.contains(QStringLiteral("7 列が必要ですが、3 列でした"))) return true;
            return false;
        };
        QVERIFY2(QTest::qWaitFor(reported), qPrintable(window.messageLog().entries().isEmpty()
                                                            ? QString() : window.messageLog().entries().back().text));
    }

    void runStepsNameTheOffsetAsTheUserReadsIt() {
        // English (no translation installed): the core's line, dθz and degrees as the docs write them.
        snapid::cell::RecoveryStep approach;
        approach.kind = snapid::cell::RecoveryStepKind::Approach;
        approach.description = snapid::formatMessage("run.approach", {"+1.50", "-1.50"});
        QCOMPARE(snapid::studio::recoveryStepText(approach), QStringLiteral("start pose with offset dx +1.50 mm, dθz -1.50°"));
        const QStringList steps = snapid::widgets::motionPlanText(snapid::planRecovery(7, 4.85, snapid::RecoverySettings{}));
        QCOMPARE(steps.at(1), QStringLiteral("correct the offset: -1.00 mm in x, +1.00° about z"));
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        QCOMPARE(snapid::studio::recoveryStepText(approach), QStringLiteral("オフセット dx +1.50 mm、dθz -1.50° の開始姿勢"));
        // A run log written before the wording changed still reads in Japanese (an earlier run's plan).
        const QString logged = snapid::studio::coreMessageText("correct the offset: -1.00 mm in x, +1.00 deg about z");
        QVERIFY2(logged.endsWith(QStringLiteral("x 方向 -1.00 mm、z 軸回り +1.00°")), qPrintable(logged));
        QCOMPARE(snapid::studio::coreMessageText("start pose with offset dx +1.50 mm, dtheta_z -1.50 deg"),
                 QStringLiteral("オフセット dx +1.50 mm、dθz -1.50° の開始姿勢"));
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

    void theRunDockNamesTheRunStatusInJapanese() {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(project.toStdString(), "run ja");
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(project));
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
        window.findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger();
        auto* panel = window.findChild<QDockWidget*>(QStringLiteral("runPanel"))->findChild<snapid::studio::run::RunPanel*>();
        QVERIFY(panel);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"))->setValue(1.5);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"))->setValue(-1.5);
        QSignalSpy identified(panel, &snapid::studio::run::RunPanel::runIdentified);
        auto* runButton = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QVERIFY(QTest::qWaitFor([runButton] { return runButton->isEnabled(); }, 5000));
        QTest::mouseClick(runButton, Qt::LeftButton);
        QVERIFY(identified.wait(20000));
        const auto* plan = panel->findChild<QListWidget*>(QStringLiteral("planList"));
        for (int row = 0; row < plan->count(); ++row) QVERIFY2(containsJapanese(plan->item(row)->text()), qPrintable(plan->item(row)->text()));
        QSignalSpy ended(panel, &snapid::studio::run::RunPanel::runEnded);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("simulateButton")), Qt::LeftButton);
        QVERIFY(ended.wait(20000));
        // Execute says why it is off in Japanese, the status word included (the run log keeps "simulated").
        const QString why = panel->findChild<QPushButton*>(QStringLiteral("executeButton"))->toolTip();
        QVERIFY2(why.contains(QStringLiteral("（シミュレーション済み）")) && !why.contains(QLatin1String("simulated")), qPrintable(why));
    }

    void commandLineLanguageOverridesForOneRun() {
        const auto parse = [](const QStringList& args) {
            return snapid::studio::parseStudioCommandLine(QStringList{QStringLiteral("snapid-studio")} + args);
        };
        const auto ja = parse({QStringLiteral("--language"), QStringLiteral("ja")});
        QVERIFY(!ja.exitNow);
        QCOMPARE(ja.options.language, QStringLiteral("ja"));
        QCOMPARE(parse({QStringLiteral("--language"), QStringLiteral("system")}).options.language, QStringLiteral("system"));
        QVERIFY(parse({}).options.language.isEmpty());
        const auto unknown = parse({QStringLiteral("--language"), QStringLiteral("xx")});
        QVERIFY(unknown.exitNow);
        QCOMPARE(unknown.exitCode, 2);
        QVERIFY2(unknown.output.contains(QStringLiteral("'xx'")), qPrintable(unknown.output));
        QVERIFY(QSettings().value(QLatin1String(snapid::studio::kLanguageSettingKey)).toString().isEmpty());
    }

private:
    std::unique_ptr<MainWindow> openWindow() {
        snapid::studio::StudioOptions options;
        options.projectFolder = _projectDir.path();
        auto window = std::make_unique<MainWindow>(options);
        window->setInteractive(false);
        window->show();
        if (!window->openProject(_projectDir.path())) return nullptr;
        return window;
    }

    static CollectionWizard* openWizard(MainWindow& window) {
        QAction* action = window.findChild<QAction*>(QStringLiteral("collectDataAction"));
        if (!action) return nullptr;
        action->trigger();
        CollectionWizard* wizard = nullptr;
        if (!QTest::qWaitFor([&] {
                return (wizard = window.findChild<CollectionWizard*>(QStringLiteral("collectionWizard"))) != nullptr;
            }))
            return nullptr;
        return wizard;
    }

    QTemporaryDir _projectDir;
};

QTEST_MAIN(TestStudioTranslations)
#include "tst_studio_translations.moc"
