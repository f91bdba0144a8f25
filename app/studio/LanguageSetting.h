// SPDX-License-Identifier: Apache-2.0
// The Studio's language choice: QSettings `ui/language`, read once at start-up (a change applies
// after a restart). "" or "system" follows the system locale; otherwise a language code ("en", "ja").
#pragma once

#include <QLocale>
#include <QString>

namespace snapid::studio {

/// The QSettings key of the language choice.
inline constexpr char kLanguageSettingKey[] = "ui/language";
/// The choice that follows QLocale::system().
inline constexpr char kSystemLanguage[] = "system";

/// The stored choice: "system" when the key is unset or empty, else the stored code.
QString storedLanguage();
/// Stores `choice` ("system" or a language code) for the next start.
void storeLanguage(const QString& choice);
/// The locale whose translations the Studio loads for `choice`: QLocale::system() for "system"
/// (or ""), else QLocale(choice).
QLocale localeForLanguage(const QString& choice);

} // namespace snapid::studio
