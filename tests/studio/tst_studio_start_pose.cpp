// SPDX-License-Identifier: Apache-2.0
// A taught start pose in the collection wizard, on the virtual cell: jogged from the start pose
// (+x twice) and taught, it shifts the trials' start poses (the arm's pose during a trial shows it),
// is kept in the project, and a resume of the campaign runs from it even when the project's taught
// pose changed meanwhile; Reset to nominal undoes it; a pose outside the envelope is refused.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/StartPoseShift.h"

#include "cell/SafetyLimits.h"
#include "method/Dataset.h"
#include "project/Project.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QtTest>

#include <cmath>
#include <filesystem>

using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::test::child;
using snapid::test::click;
using State = snapid::studio::CollectionRunPage::State;
namespace fs = std::filesystem;

class TestStudioStartPose : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_start_pose"));
        QVERIFY(_dir.isValid());
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::No);
    }

    void taughtStartPoseShiftsTheTrialsAndAResumeKeepsIt() {
        const QString folder = makeProject("teach");
        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / "taught";
        {
            auto window = snapid::test::openCollectionWindow(folder);
            CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
            QVERIFY(wizard);
            snapid::test::setLinePlan(*wizard, "taught", 1.0);
            click(wizard->button(QWizard::NextButton));
            QCOMPARE(wizard->currentId(), int(CollectionWizard::CellCheckPageId));
            auto* taught = child<QLabel>(wizard, "taughtStartPose");
            QVERIFY2(taught->text().contains(QStringLiteral("nominal")), qPrintable(taught->text()));
            click(child<QPushButton>(wizard, "zeroSensorButton"));
            QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>(wizard, "checkZero")->text().contains(QStringLiteral("zeroed")), 5000);
            // Teaching needs a known reference: the start pose first, then the jogs.
            QVERIFY(!child<QPushButton>(wizard, "teachStartPose")->isEnabled());
            QTRY_VERIFY(child<QPushButton>(wizard, "jogHome")->isEnabled());
            click(child<QPushButton>(wizard, "jogHome"));
            QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(wizard, "teachStartPose")->isEnabled(), 5000);
            auto* step = child<QComboBox>(wizard, "jogStep");
            step->setCurrentIndex(step->findData(0.5));
            for (int k = 0; k < 2; ++k) {
                QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(wizard, "jogXPlus")->isEnabled(), 5000);
                click(child<QPushButton>(wizard, "jogXPlus"));
            }
            QTRY_VERIFY_WITH_TIMEOUT(child<QPushButton>(wizard, "teachStartPose")->isEnabled(), 5000);
            click(child<QPushButton>(wizard, "teachStartPose"));
            QTRY_VERIFY_WITH_TIMEOUT(taught->text().contains(QStringLiteral("taught, x 1.00 mm, y 0.00 mm, z 0.00 mm")), 5000);
            QCOMPARE(wizard->startPoseShift(), (snapid::studio::StartPoseShift{1.0, 0.0, 0.0}));
            // Kept in the project: a new campaign starts from it.
            QCOMPARE(snapid::studio::taughtStartPoseShift(snapid::project::Project::open(folder.toStdString())).dx_mm, 1.0);

            click(child<QCheckBox>(wizard, "startPoseConfirmed"));
            QTRY_VERIFY(wizard->button(QWizard::CommitButton)->isEnabled());
            click(wizard->button(QWizard::CommitButton));
            auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
            QVERIFY(child<QLabel>(wizard, "collectionStartPose")->text().contains(QStringLiteral("x 1.00 mm")));
            // The first trial (dx -1 mm) ran from the taught pose: the arm is 1 mm further in +x
            // than the offset alone (the procedure moves the tool only in z after the start pose).
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            QVERIFY2(std::abs(snapid::test::virtualTcp_mm(*window).x() - (1.0 - 1.0)) < 0.05, qPrintable(QString::number(snapid::test::virtualTcp_mm(*window).x())));
            click(child<QPushButton>(wizard, "collectionConfirm"));
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Running || run->state() == State::WaitingForOutcome, 5000);
            click(child<QPushButton>(wizard, "collectionAbort"));
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Aborted, 10000);
            wizard->close();
            // The dataset keeps the planned offset: the taught pose is the new nominal.
            QCOMPARE(snapid::loadDataset(dataset).trials.at(0).offset->dx_mm, -1.0);
        }
        // A new nominal taught elsewhere meanwhile must not change the campaign's own start pose.
        {
            auto project = snapid::project::Project::open(folder.toStdString());
            snapid::studio::setTaughtStartPoseShift(project, {});
            project.save();
        }
        dialogs().setAnswer(QMessageBox::Yes);
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(dialogs().waitForDialog(10000));
        CollectionWizard* wizard = snapid::test::findCollectionWizard(*window);
        QVERIFY(wizard);
        QCOMPARE(wizard->startPoseShift().dx_mm, 1.0);
        QVERIFY(child<QLabel>(wizard, "collectionStartPose")->text().contains(QStringLiteral("x 1.00 mm")));
        auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000); // t0002: dx 0
        QVERIFY2(std::abs(snapid::test::virtualTcp_mm(*window).x() - 1.0) < 0.05, qPrintable(QString::number(snapid::test::virtualTcp_mm(*window).x())));
        click(child<QPushButton>(wizard, "collectionAbort"));
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Aborted, 10000);
        wizard->close();
    }

    void resetToNominalUndoesATaughtPose() {
        const QString folder = makeProject("nominal");
        {
            auto project = snapid::project::Project::open(folder.toStdString());
            snapid::studio::setTaughtStartPoseShift(project, {0.5, -0.5, 0.0});
            project.save();
        }
        auto window = snapid::test::openCollectionWindow(folder);
        CollectionWizard* wizard = snapid::test::openCollectionWizard(*window);
        QVERIFY(wizard);
        QCOMPARE(wizard->startPoseShift(), (snapid::studio::StartPoseShift{0.5, -0.5, 0.0}));
        snapid::test::setLinePlan(*wizard, "nominal", 1.0);
        click(wizard->button(QWizard::NextButton));
        auto* taught = child<QLabel>(wizard, "taughtStartPose");
        QVERIFY2(taught->text().contains(QStringLiteral("x 0.50 mm, y -0.50 mm")), qPrintable(taught->text()));
        QTRY_VERIFY(child<QPushButton>(wizard, "jogHome")->isEnabled());
        click(child<QPushButton>(wizard, "resetStartPose"));
        QVERIFY2(taught->text().contains(QStringLiteral("nominal")), qPrintable(taught->text()));
        QVERIFY(wizard->startPoseShift().isNominal());
        QVERIFY(snapid::studio::taughtStartPoseShift(snapid::project::Project::open(folder.toStdString())).isNominal());
        QVERIFY(!child<QPushButton>(wizard, "resetStartPose")->isEnabled());
        wizard->close();
    }

    void startPoseShiftOutsideTheEnvelopeIsRefused() {
        const snapid::cell::SafetyLimits limits; // workspace +-10 mm in x
        const std::vector<snapid::cell::PoseOffset> plan{{.dx_mm = -2.0}, {.dx_mm = 2.0}};
        QVERIFY(snapid::studio::startPoseShiftVerdict(limits, {7.5, 0.0, 0.0}, plan).allowed);
        const auto refused = snapid::studio::startPoseShiftVerdict(limits, {8.5, 0.0, 0.0}, plan);
        QVERIFY(!refused.allowed);
        QVERIFY2(QString::fromStdString(refused.reason).contains(QStringLiteral("workspaceX_mm")), refused.reason.c_str());
        QVERIFY(!snapid::studio::startPoseShiftVerdict(limits, {0.0, 0.0, 10.5}, {}).allowed);
    }
private:
    QString makeProject(const QString& name) {
        const QString folder = _dir.filePath(name);
        snapid::project::Project::create(folder.toStdString(), name.toStdString());
        return folder;
    }

    QTemporaryDir _dir;
};

QTEST_MAIN(TestStudioStartPose)
#include "tst_studio_start_pose.moc"
