// SPDX-License-Identifier: Apache-2.0
// View ▸ Language: System / English / 日本語 ... The choice is stored (LanguageSetting) and applies
// after a restart, which a message says; the running window keeps its language.
#pragma once

#include <QMenu>

class QActionGroup;

namespace snapid::studio {

class LanguageMenu : public QMenu {
    Q_OBJECT
public:
    /// `current` is the choice the running Studio started with ("system" or a language code).
    LanguageMenu(const QString& current, QWidget* parent = nullptr);

signals:
    /// A new choice was stored (it applies after a restart).
    void languageChosen(const QString& choice);

protected:
    void changeEvent(QEvent* event) override;

private:
    void choose(const QString& choice);
    void retranslateUi();

    QActionGroup* _group = nullptr;
    QAction* _system = nullptr;
    QString _startedWith;
};

} // namespace snapid::studio
