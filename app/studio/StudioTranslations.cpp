// SPDX-License-Identifier: Apache-2.0
#include "StudioTranslations.h"

#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLoggingCategory>
#include <QTranslator>

Q_LOGGING_CATEGORY(lcTranslations, "snapid.studio.translations")

namespace snapid::studio {

namespace {
// SnapID's catalogues, one per source tree (translations/CMakeLists.txt); the Studio's last so
// that its strings win where a context appears in both.
const char* const kCatalogues[] = {"snapid_widgets", "snapid_studio"};
} // namespace

StudioTranslations::StudioTranslations() = default;

StudioTranslations::~StudioTranslations() { remove(); }

QStringList StudioTranslations::searchFolders() {
    QStringList folders;
    if (qEnvironmentVariableIsSet("SNAPID_TRANSLATIONS_DIR")) folders << qEnvironmentVariable("SNAPID_TRANSLATIONS_DIR");
    folders << QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/snapid/translations"));
    folders << QStringLiteral(":/i18n");
    return folders;
}

QStringList StudioTranslations::availableLanguages() {
    QStringList languages{QStringLiteral("en")};
    const QString prefix = QStringLiteral("snapid_studio_");
    for (const QString& folder : searchFolders()) {
        const QStringList files = QDir(folder).entryList({prefix + QStringLiteral("*.qm")}, QDir::Files);
        for (const QString& file : files) {
            const QString language = file.mid(prefix.size()).chopped(3); // "snapid_studio_ja.qm" -> "ja"
            if (!language.isEmpty() && !languages.contains(language)) languages << language;
        }
    }
    languages.sort();
    return languages;
}

QStringList StudioTranslations::install(const QLocale& locale) {
    remove();
    QStringList loaded;
    if (locale.language() == QLocale::English || locale.language() == QLocale::C) {
        qCInfo(lcTranslations).noquote() << tr("Language %1: English, the source language").arg(locale.name());
        return loaded; // (Qt ships a qtbase_en.qm; loading it would only cost time)
    }
    const auto load = [&](const QString& catalogue, const QStringList& folders) {
        for (const QString& folder : folders) {
            auto translator = std::make_unique<QTranslator>();
            // Tries locale.uiLanguages() in order: snapid_studio_ja_JP.qm, snapid_studio_ja.qm, ...
            if (!translator->load(locale, catalogue, QStringLiteral("_"), folder)) continue;
            if (translator->language().startsWith(QLatin1String("en"))) return; // the source language
            loaded << translator->filePath();
            QCoreApplication::installTranslator(translator.get());
            _installed.push_back(std::move(translator));
            return;
        }
    };
    // Qt's own first: SnapID's catalogues are installed later and so are searched first.
    load(QStringLiteral("qtbase"), {QLibraryInfo::path(QLibraryInfo::TranslationsPath)});
    const QStringList folders = searchFolders();
    for (const char* catalogue : kCatalogues) load(QString::fromLatin1(catalogue), folders);
    // Logged once the translators are in: a Japanese start logs this line in Japanese.
    if (loaded.isEmpty())
        qCInfo(lcTranslations).noquote() << tr("Language %1: no translation, English").arg(locale.name());
    else
        qCInfo(lcTranslations).noquote() << tr("Language %1: %2").arg(locale.name(), loaded.join(QStringLiteral(", ")));
    return loaded;
}

void StudioTranslations::remove() {
    for (const auto& translator : _installed) QCoreApplication::removeTranslator(translator.get());
    _installed.clear();
}

} // namespace snapid::studio
