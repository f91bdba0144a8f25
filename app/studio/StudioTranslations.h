// SPDX-License-Identifier: Apache-2.0
// The Studio's translators: Qt's own strings (qtbase_<lang>.qm, standard dialog buttons), the
// views' (snapid_widgets_<lang>.qm) and the Studio's (snapid_studio_<lang>.qm), installed on the
// application before the window is built. English is the source language and needs none.
#pragma once

#include <QCoreApplication>
#include <QLocale>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

class QTranslator;

namespace snapid::studio {

class StudioTranslations {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::StudioTranslations)

public:
    StudioTranslations();
    ~StudioTranslations(); ///< removes the translators it installed
    StudioTranslations(const StudioTranslations&) = delete;
    StudioTranslations& operator=(const StudioTranslations&) = delete;

    /// Removes what an earlier call installed, then installs every catalogue found for `locale`
    /// (its uiLanguages(), e.g. ja_JP then ja). Returns the files loaded; empty for English or a
    /// language SnapID has no translation for (the UI then stays English). Logs the outcome
    /// ("Language ja: ...") after installing, so in the language just installed.
    QStringList install(const QLocale& locale);
    /// Removes the installed translators (the UI goes back to English on the next retranslate).
    void remove();

    /// Where SnapID's .qm files are looked for, first match wins: $SNAPID_TRANSLATIONS_DIR, the
    /// installed <prefix>/share/snapid/translations beside <prefix>/bin, then the copy embedded
    /// in the program (:/i18n).
    static QStringList searchFolders();
    /// The languages the Studio can show: "en" and every language with a snapid_studio_<lang>.qm
    /// in the search folders, sorted.
    static QStringList availableLanguages();

private:
    std::vector<std::unique_ptr<QTranslator>> _installed;
};

} // namespace snapid::studio
