// SPDX-License-Identifier: Apache-2.0
#include "LanguageMenu.h"

#include "LanguageSetting.h"
#include "StudioTranslations.h"

#include <QActionGroup>
#include <QEvent>
#include <QLocale>
#include <QMessageBox>

namespace snapid::studio {

namespace {
// A language's own name ("日本語"), never translated, so a user who cannot read the current
// language still finds theirs.
QString endonym(const QString& code) {
    if (code == QLatin1String("en")) return QStringLiteral("English");
    const QString name = QLocale(code).nativeLanguageName();
    return name.isEmpty() ? code : name.left(1).toUpper() + name.mid(1);
}
} // namespace

LanguageMenu::LanguageMenu(const QString& current, QWidget* parent) : QMenu(parent), _startedWith(current) {
    setObjectName(QStringLiteral("languageMenu"));
    _group = new QActionGroup(this);
    _group->setExclusive(true);
    const auto add = [this](const QString& choice, const QString& text) {
        QAction* action = addAction(text);
        action->setCheckable(true);
        action->setData(choice);
        action->setObjectName(QStringLiteral("language_") + choice);
        _group->addAction(action);
        connect(action, &QAction::triggered, this, [this, choice] { choose(choice); });
        return action;
    };
    _system = add(QString::fromLatin1(kSystemLanguage), QString());
    addSeparator();
    for (const QString& code : StudioTranslations::availableLanguages()) add(code, endonym(code));
    const QString stored = storedLanguage();
    for (QAction* action : _group->actions())
        if (action->data().toString() == stored) action->setChecked(true);
    if (!_group->checkedAction()) _system->setChecked(true);
    retranslateUi();
}

void LanguageMenu::choose(const QString& choice) {
    if (choice == storedLanguage()) return;
    storeLanguage(choice);
    emit languageChosen(choice);
    QMessageBox::information(parentWidget() ? parentWidget()->window() : nullptr, tr("Language"),
                             choice == _startedWith
                                 ? tr("SnapID Studio keeps its current language.")
                                 : tr("The new language applies the next time SnapID Studio starts."));
}

void LanguageMenu::retranslateUi() {
    setTitle(tr("&Language"));
    _system->setText(tr("&System (%1)").arg(endonym(QLocale::system().name().section(QLatin1Char('_'), 0, 0))));
    _system->setToolTip(tr("Follows the desktop's language"));
}

void LanguageMenu::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QMenu::changeEvent(event);
}

} // namespace snapid::studio
