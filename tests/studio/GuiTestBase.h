// SPDX-License-Identifier: Apache-2.0
// The base of the Studio's GUI tests: settings in a temporary place, modal dialogs intercepted
// (their text recorded, closed with a chosen button) so that GUI paths run headless, and a
// simulated dataset in a temporary project.
#pragma once

#include <QList>
#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QTemporaryDir>
#include <QTimer>

namespace snapid {
struct Dataset;
}

namespace snapid::test {

/// Watches for modal dialogs (QMessageBox, QDialog) every 20 ms; records each one and closes it:
/// a message box with `answer` (or its escape button), any other dialog with reject().
class DialogInterceptor : public QObject {
    Q_OBJECT
public:
    struct SeenDialog {
        QString className;
        QString title;
        QString text; ///< the message box's text and informative text
    };

    explicit DialogInterceptor(QObject* parent = nullptr);

    void setAnswer(QMessageBox::StandardButton answer) { _answer = answer; }
    const QList<SeenDialog>& seen() const { return _seen; }
    void clear() { _seen.clear(); }
    /// Off: dialogs are left to the test (a file dialog it fills in as a user would); on again after.
    void setActive(bool active) { active ? _timer.start() : _timer.stop(); }
    /// True once a dialog has been seen (within `timeout_ms`).
    bool waitForDialog(int timeout_ms = 5000);

private:
    void check();

    QTimer _timer;
    QMessageBox::StandardButton _answer = QMessageBox::NoButton;
    QList<SeenDialog> _seen;
};

class GuiTestBase : public QObject {
    Q_OBJECT
public:
    GuiTestBase();

protected:
    /// Call from initTestCase(): QSettings in a temporary ini folder, test-mode standard paths.
    void setUpIsolatedSettings(const QString& testName);
    DialogInterceptor& dialogs() { return _dialogs; }
    QString settingsFolder() const { return _settingsDir.path(); }

    /// A realistic dataset from the virtual cell: every 7th pattern of the paper's 9 x 9 grid
    /// (12 trials, all nine states' neighbourhoods), deterministic.
    static const snapid::Dataset& simulatedDataset();
    /// A project in `folder` named `name` holding simulatedDataset() as its active dataset "train".
    static void writeProjectWithDataset(const QString& folder, const QString& name);

private:
    QTemporaryDir _settingsDir;
    DialogInterceptor _dialogs;
};

} // namespace snapid::test
