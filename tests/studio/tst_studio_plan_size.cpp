// SPDX-License-Identifier: Apache-2.0
// The collection wizard's plan page warns, before any trial runs, when the plan is too small for
// the default settings (issue 13, item 5): the paper's grid does not warn, a 5 x 5 grid at
// 1 mm / 1 deg does (states 1 and 2 keep 2 trials per fold for 2 fPCA scores: 1 score there), and
// repeating it three times clears the warning. The warning never blocks the campaign.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

using snapid::studio::CollectionWizard;
using snapid::test::child;

class TestStudioPlanSize : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_plan_size"));
        QVERIFY(_dir.isValid());
        QSettings().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    void planPageWarnsBeforeAPlanTooSmallToTrain() {
        auto window = snapid::test::openCollectionWindow(snapid::test::makeCollectionProject(_dir, "plan-size"));
        QVERIFY(window);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        QVERIFY(QTest::qWaitForWindowExposed(wizard));
        auto* warning = child<QLabel>(wizard, "collectionPlanSizeWarning");
        QVERIFY(warning);

        // The paper's 81-offset grid (the default) trains.
        QVERIFY(child<QLabel>(wizard, "collectionPlanSummary")->text().contains(QStringLiteral("81 trials")));
        QVERIFY(!warning->isVisible());

        child<QDoubleSpinBox>(wizard, "gridStepX")->setValue(1.0);
        child<QDoubleSpinBox>(wizard, "gridStepTheta")->setValue(1.0);
        QVERIFY(warning->isVisible());
        QVERIFY2(warning->text().contains(QStringLiteral("states 1 and 2 get only 3 trials together")) &&
                     warning->text().contains(QStringLiteral("leaves 2 of them, too few to fit 2 scores")) &&
                     warning->text().contains(QStringLiteral("uses 1 score(s) instead")),
                 qPrintable(warning->text()));
        QVERIFY(wizard->button(QWizard::NextButton)->isEnabled()); // a warning, not a refusal

        child<QSpinBox>(wizard, "collectionRepeats")->setValue(3); // 3 + 6 trials: 7 left per fold
        QVERIFY(!warning->isVisible());

        child<QSpinBox>(wizard, "collectionRepeats")->setValue(1);
        child<QDoubleSpinBox>(wizard, "gridRangeX")->setValue(0.0);
        child<QDoubleSpinBox>(wizard, "gridRangeTheta")->setValue(0.0); // the centre alone: state 1
        QVERIFY2(warning->isVisible() && warning->text().contains(QStringLiteral("reaches 1 state")),
                 qPrintable(warning->text()));
    }

private:
    QTemporaryDir _dir;
};

QTEST_MAIN(TestStudioPlanSize)
#include "tst_studio_plan_size.moc"
