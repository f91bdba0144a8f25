// SPDX-License-Identifier: Apache-2.0
// Input as a user gives it: the wheel over an unfocused spin box, New Project on a new or a
// non-empty folder, Ctrl+N from the trial filter.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "ViewDock.h"

#include "trialbrowser/TrialBrowserWidget.h"

#include <QAbstractSpinBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QWheelEvent>
#include <QtTest>

#include <fstream>

using snapid::studio::MainWindow;

namespace {

// One notch of the wheel over the middle of `widget`, delivered as the window system does.
void wheelOver(QWidget* widget) {
    const QPointF local = QRectF(widget->rect()).center();
    QWheelEvent event(local, widget->mapToGlobal(local), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

bool showAndActivate(QWidget& window) {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    window.activateWindow();
    return QTest::qWaitForWindowActive(&window);
}

} // namespace

class TestStudioInput : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_input"));
        QVERIFY(_dir.isValid());
        _project = _dir.filePath(QStringLiteral("grid"));
        writeProjectWithDataset(_project, QStringLiteral("Grid"));
    }
    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::NoButton);
    }

    void theWheelChangesOnlyAFocusedSpinBox() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QVERIFY(window.openProject(_project));
        auto* dock = window.findChild<QDockWidget*>(QStringLiteral("trainingSettings"));
        QVERIFY(dock);
        dock->show();
        dock->raise();
        QTest::qWait(100);
        QList<QAbstractSpinBox*> boxes;
        for (QAbstractSpinBox* box : dock->findChildren<QAbstractSpinBox*>())
            if (box->isEnabled() && box->isVisible()) boxes << box;
        QVERIFY(!boxes.isEmpty());
        auto* box = qobject_cast<QDoubleSpinBox*>(boxes.front());
        for (QAbstractSpinBox* b : boxes)
            if (!box) box = qobject_cast<QDoubleSpinBox*>(b);
        QVERIFY(box);
        box->setValue((box->minimum() + box->maximum()) / 2); // room both ways
        window.dock(QStringLiteral("trialBrowser"))->widget()->setFocus();
        QVERIFY(!box->hasFocus());
        const double before = box->value();

        wheelOver(box); // scrolling the dock over the box
        QCOMPARE(box->value(), before);
        QVERIFY(!box->hasFocus()); // nor does the wheel take the focus

        box->setFocus(); // clicked into: now the wheel is meant for it
        QTRY_VERIFY(box->hasFocus());
        wheelOver(box);
        QVERIFY2(box->value() != before, "a focused spin box must still take the wheel");
    }

    void newProjectCreatesAMissingFolderAndRefusesANonEmptyOne() {
        MainWindow window;
        const QString fresh = _dir.filePath(QStringLiteral("not/there/yet"));
        QVERIFY(!QFileInfo::exists(fresh));
        QVERIFY(window.newProject(fresh, QStringLiteral("Yet")));
        QVERIFY(QFileInfo(fresh + QStringLiteral("/project.json")).isFile());
        QVERIFY(dialogs().seen().isEmpty());

        const QString used = _dir.filePath(QStringLiteral("used"));
        QVERIFY(QDir().mkpath(used));
        std::ofstream(QDir(used).filePath(QStringLiteral("notes.txt")).toStdString()) << "mine\n";
        QVERIFY(!window.newProject(used, QStringLiteral("Used")));
        QVERIFY(dialogs().waitForDialog());
        const QString text = dialogs().seen().front().text;
        QVERIFY2(text.contains(QStringLiteral("is not empty")) && text.contains(QStringLiteral("used")), qPrintable(text));
        QVERIFY(!QFileInfo::exists(used + QStringLiteral("/project.json")));
    }

    void ctrlNWorksFromTheTrialFilter() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QLineEdit* filter =
            window.findChild<snapid::widgets::TrialBrowserWidget*>()->filterEdit();
        filter->setFocus();
        QTRY_VERIFY(filter->hasFocus());
        QTest::keyClick(filter, Qt::Key_N, Qt::ControlModifier); // New Project's file dialog opens
        QVERIFY(dialogs().waitForDialog());
        QCOMPARE(dialogs().seen().front().className, QStringLiteral("QFileDialog"));
    }

private:
    QTemporaryDir _dir;
    QString _project;
};

QTEST_MAIN(TestStudioInput)
#include "tst_studio_input.moc"
