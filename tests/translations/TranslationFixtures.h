// SPDX-License-Identifier: Apache-2.0
// What the Studio translation suites (tst_studio_translations_*) share: telling Japanese text
// from English, isolated settings, and the main window opened on a project with a dataset.
#pragma once

#include "GuiTestBase.h"

#include "MainWindow.h"
#include "StudioCommandLine.h"
#include "workflows/collection/CollectionWizard.h"

#include <QAction>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

namespace snapid::test {

/// Kana or CJK ideographs anywhere in `text`.
inline bool containsJapanese(const QString& text) {
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        if ((u >= 0x3040 && u <= 0x30ff) || (u >= 0x4e00 && u <= 0x9fff)) return true; // kana, CJK ideographs
    }
    return false;
}

/// The base of the suites' test classes (their own QObject classes add the slots).
class StudioTranslationsTestBase : public GuiTestBase {
protected:
    /// From initTestCase(): settings in a temporary place under the suite's name and, for a suite
    /// that opens the window, the project openWindow() opens.
    void setUpSuite(const QString& suiteName, bool opensWindows) {
        setUpIsolatedSettings(suiteName);
        if (!opensWindows) return;
        QVERIFY(_projectDir.isValid());
        writeProjectWithDataset(_projectDir.path(), QStringLiteral("i18n"));
    }

    /// From init(): no language chosen, every dialog answered with OK.
    void resetSettings() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Ok);
    }

    /// The main window on the suite's project (a simulated dataset), or null when it does not open.
    std::unique_ptr<studio::MainWindow> openWindow() {
        studio::StudioOptions options;
        options.projectFolder = _projectDir.path();
        auto window = std::make_unique<studio::MainWindow>(options);
        window->setInteractive(false);
        window->show();
        if (!window->openProject(_projectDir.path())) return nullptr;
        return window;
    }

    static studio::CollectionWizard* openWizard(studio::MainWindow& window) {
        QAction* action = window.findChild<QAction*>(QStringLiteral("collectDataAction"));
        if (!action) return nullptr;
        action->trigger();
        studio::CollectionWizard* wizard = nullptr;
        if (!QTest::qWaitFor([&] {
                return (wizard = window.findChild<studio::CollectionWizard*>(QStringLiteral("collectionWizard"))) != nullptr;
            }))
            return nullptr;
        return wizard;
    }

private:
    QTemporaryDir _projectDir;
};

} // namespace snapid::test
