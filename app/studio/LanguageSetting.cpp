// SPDX-License-Identifier: Apache-2.0
#include "LanguageSetting.h"

#include <QSettings>

namespace snapid::studio {

QString storedLanguage() {
    const QString stored = QSettings().value(QLatin1String(kLanguageSettingKey)).toString().trimmed();
    return stored.isEmpty() ? QString::fromLatin1(kSystemLanguage) : stored;
}

void storeLanguage(const QString& choice) {
    QSettings().setValue(QLatin1String(kLanguageSettingKey), choice);
}

QLocale localeForLanguage(const QString& choice) {
    if (choice.isEmpty() || choice == QLatin1String(kSystemLanguage)) return QLocale::system();
    return QLocale(choice);
}

} // namespace snapid::studio
