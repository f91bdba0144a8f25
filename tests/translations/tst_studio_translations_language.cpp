// SPDX-License-Identifier: Apache-2.0
// Choosing the Studio's language: with `ui/language` = ja (and with the system locale Japanese,
// which ctest sets for this suite) the main menus and the collection wizard's pages and buttons
// show the shipped Japanese; with `en` they stay English; View ▸ Language stores the choice for
// the next start; --language overrides it for one run; the "Language ..." log line comes in the
// language installed.
#include "TranslationFixtures.h"

#include "CoreMessageText.h"
#include "LanguageSetting.h"
#include "MessageLog.h"
#include "StudioTranslations.h"

#include "cell/SafetyEnvelope.h"

#include <QAbstractButton>
#include <QFile>
#include <QLibraryInfo>
#include <QMenu>
#include <QMenuBar>
#include <QtTest>

using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using snapid::studio::StudioTranslations;
using snapid::test::containsJapanese;

namespace {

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

class TestStudioTranslationsLanguage : public snapid::test::StudioTranslationsTestBase {
    Q_OBJECT
private slots:
    void initTestCase() { setUpSuite(QStringLiteral("tst_studio_translations_language"), true); }
    void init() { resetSettings(); }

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
};

QTEST_MAIN(TestStudioTranslationsLanguage)
#include "tst_studio_translations_language.moc"
