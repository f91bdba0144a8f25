// SPDX-License-Identifier: Apache-2.0
// Input as a user gives it: the wheel over an unfocused spin box, New Project on a new or a
// non-empty folder, Ctrl+N from the trial filter, numbers typed into the Run dock's offset and
// the collection wizard's plan (what is typed stays, a bad entry is refused visibly).
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "ViewDock.h"
#include "workflows/CheckedSpinBox.h"
#include "workflows/run/RunPanel.h"

#include "CollectionTestSupport.h"

#include "trialbrowser/TrialBrowserWidget.h"

#include <QAbstractSpinBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QWizard>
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

/// Selects all of `box`'s entry and types `text` key by key, as a user does.
void typeInto(QAbstractSpinBox* box, const QString& text) {
    box->setFocus();
    QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClick(box, Qt::Key_Delete);
    QTest::keyClicks(box, text);
}

/// What is in the entry without the unit suffix (the number part the user types over).
QString entryText(QAbstractSpinBox* box) {
    QString text = box->findChild<QLineEdit*>()->text();
    if (auto* d = qobject_cast<QDoubleSpinBox*>(box); d && text.endsWith(d->suffix())) text.chop(d->suffix().size());
    return text;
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

    void theRunDocksOffsetKeepsWhatIsTypedAndRefusesBadEntries() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QVERIFY(window.openProject(_project));
        window.findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger();
        auto* panel = window.findChild<snapid::studio::run::RunPanel*>();
        QVERIFY(panel);
        auto* dx = panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"));
        auto* run = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        auto* range = panel->findChild<QLabel*>(QStringLiteral("runDxSpinRange"));
        QVERIFY(dx && run && range);
        QVERIFY2(range->text().contains(QStringLiteral("-4.00")) && range->text().contains(QStringLiteral("4.00 mm")),
                 qPrintable(range->text())); // the range beside the field
        dx->setValue(1.5);
        for (const QString typed : {QStringLiteral("9.5"), QStringLiteral("-1e3"), QStringLiteral("99"), QStringLiteral("abc")}) {
            const double before = dx->value();
            typeInto(dx, typed);
            QCOMPARE(entryText(dx), typed); // nothing dropped, nothing replaced
            QVERIFY(!dx->hasAcceptableInput());
            if (typed != QStringLiteral("-1e3")) QCOMPARE(dx->value(), before); // ("-1" was valid on the way)
            QTRY_VERIFY(!run->isEnabled()); // ... Run refuses, saying why
            QVERIFY2(panel->entryProblem().contains(typed) && panel->entryProblem().contains(QStringLiteral("4.00")),
                     qPrintable(panel->entryProblem()));
            QVERIFY(!panel->runInsertion());
            QTest::keyClick(dx, Qt::Key_Return); // Enter and focus out keep the entry too
            window.dock(QStringLiteral("trialBrowser"))->widget()->setFocus();
            QTRY_VERIFY(!dx->hasFocus());
            QCOMPARE(entryText(dx), typed);
            QVERIFY(dx->toolTip().contains(typed));
        }
        typeInto(dx, QStringLiteral("2.5"));
        QVERIFY(dx->hasAcceptableInput());
        QCOMPARE(dx->value(), 2.5);
        QVERIFY(panel->entryProblem().isEmpty());
        QTRY_VERIFY(!run->toolTip().contains(QStringLiteral("not a number"))); // the project's state decides again
    }

    void theWizardsRangeKeepsWhatIsTypedAndBlocksNext() {
        MainWindow window;
        QVERIFY(showAndActivate(window));
        QVERIFY(window.openProject(_project));
        auto* wizard = snapid::test::openCollectionWizard(window);
        QVERIFY(wizard);
        QTRY_VERIFY(wizard->isVisible());
        wizard->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(wizard));
        auto* range = wizard->findChild<QDoubleSpinBox*>(QStringLiteral("gridRangeX"));
        auto* summary = wizard->findChild<QLabel*>(QStringLiteral("collectionPlanSummary"));
        QVERIFY(range && summary);
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled());
        const double before = range->value();
        range->setFocus();
        QTRY_VERIFY(range->hasFocus());
        typeInto(range, QStringLiteral("abc99"));
        QCOMPARE(entryText(range), QStringLiteral("abc99"));
        QCOMPARE(range->value(), before);
        QVERIFY(!wizard->button(QWizard::NextButton)->isEnabled());
        QVERIFY2(summary->text().contains(QStringLiteral("abc99")) && summary->text().contains(QStringLiteral("10.00")),
                 qPrintable(summary->text()));
        typeInto(range, QStringLiteral("99")); // a number, out of the range: refused as well
        QCOMPARE(entryText(range), QStringLiteral("99"));
        QVERIFY(!wizard->button(QWizard::NextButton)->isEnabled());
        typeInto(range, QStringLiteral("1.5"));
        QCOMPARE(range->value(), 1.5);
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled());
        QVERIFY(!summary->text().contains(QStringLiteral("not a number")));
        wizard->reject();
    }

private:
    QTemporaryDir _dir;
    QString _project;
};

QTEST_MAIN(TestStudioInput)
#include "tst_studio_input.moc"
