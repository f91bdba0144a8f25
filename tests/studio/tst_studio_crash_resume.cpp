// SPDX-License-Identifier: Apache-2.0
// Resume after a real crash: a Studio process runs a wizard campaign and is killed with SIGKILL
// mid-campaign (no destructor, no close event, no flush); reopening the project in another Studio
// offers the resume, and the campaign completes with nothing lost or doubled. The same after a
// SIGTERM, which the Studio answers by stopping the arm and quitting in order (exit status 0).
//
// The Studio that crashes is this test binary run again in a child QProcess, with
// SNAPID_CRASH_CHILD_PROJECT naming the project: it opens the project, starts the campaign through
// the wizard, confirms the first kTrialsBeforeKill outcomes and no more, and runs the next trial
// paced to a quarter of the wall clock (16 s) after saying so on its stdout; the parent ends it
// there (runCampaignUntilKilled below). However loaded the machine, the child cannot finish the
// campaign first, and the end comes inside a trial's motion with exactly kTrialsBeforeKill trials
// recorded.
#include "CollectionTestSupport.h"
#include "GuiTestBase.h"

#include "CellSession.h"
#include "MainWindow.h"
#include "TerminationSignals.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"

#include "cell/VirtualCell.h"
#include "method/Dataset.h"
#include "project/Project.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>

using snapid::studio::CollectionRunPage;
using snapid::studio::CollectionWizard;
using snapid::studio::MainWindow;
using State = snapid::studio::CollectionRunPage::State;
namespace fs = std::filesystem;

namespace {

constexpr const char* kChildProjectVariable = "SNAPID_CRASH_CHILD_PROJECT";
constexpr const char* kChildSettingsVariable = "SNAPID_CRASH_CHILD_SETTINGS";
constexpr const char* kDatasetName = "crash";
constexpr int kPlannedTrials = 5;   // dx -2, -1, 0, 1, 2 mm
constexpr int kTrialsBeforeKill = 2;
constexpr double kKilledTrialTimeScale = 0.25; // the trial that is ended: ~4 s of motion in ~16 s
constexpr const char* kKilledTrialStarted = "crash child: the trial to end has started";

using snapid::test::child;
using snapid::test::readAll;

/// The trial ids dataset.json lists now (the commit point of every trial), without loading samples.
std::vector<std::string> committedIds(const fs::path& dataset) {
    std::ifstream in(dataset / "dataset.json");
    if (!in) return {};
    const nlohmann::json document = nlohmann::json::parse(in, nullptr, false);
    std::vector<std::string> ids;
    if (document.is_discarded() || !document.contains("trials")) return ids;
    for (const auto& trial : document.at("trials")) ids.push_back(trial.at("id").get<std::string>());
    return ids;
}

/// Confirms the first kTrialsBeforeKill suggested outcomes as soon as they are asked for; then
/// paces the cell slowly and says on stdout when the next trial starts (the parent ends it there).
void confirmUntilTheTrialToEnd(CollectionWizard& wizard, CollectionRunPage& run, snapid::cell::VirtualCell& cell) {
    auto confirmed = std::make_shared<int>(0);
    QObject::connect(&run, &CollectionRunPage::stateChanged, &wizard, [&wizard, &cell, confirmed](State state) {
        if (state == State::Running && *confirmed == kTrialsBeforeKill) {
            std::printf("%s\n", kKilledTrialStarted);
            std::fflush(stdout);
        }
        if (state != State::WaitingForOutcome || *confirmed == kTrialsBeforeKill) return;
        if (++*confirmed == kTrialsBeforeKill) cell.setPacing(snapid::cell::Pacing::RealTime, kKilledTrialTimeScale);
        QTimer::singleShot(0, &wizard, [&wizard] {
            if (auto* confirm = child<QPushButton>(&wizard, "collectionConfirm"); confirm && confirm->isEnabled()) confirm->click();
        });
    });
}

/// The child: a Studio that runs the campaign through the wizard until the parent kills it.
int runCampaignUntilKilled(int argc, char** argv) {
    QApplication app(argc, argv);
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, qEnvironmentVariable(kChildSettingsVariable));
    QCoreApplication::setOrganizationName(QStringLiteral("SnapIDTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_studio_crash_resume_child"));
    const QString project = qEnvironmentVariable(kChildProjectVariable);
    snapid::studio::TerminationSignals termination; // as main.cpp: SIGTERM stops the arm and quits
    auto window = snapid::test::openCollectionWindow(project);
    if (window)
        QObject::connect(&termination, &snapid::studio::TerminationSignals::terminationRequested, window.get(),
                         &MainWindow::quitWithoutAsking);
    CollectionWizard* wizard = window ? snapid::test::openCollectionWizard(*window) : nullptr;
    if (!wizard) {
        qCritical("crash child: cannot open the project %s or its wizard", qPrintable(project));
        return 2;
    }
    snapid::test::setLinePlan(*wizard, kDatasetName, 2.0);
    wizard->next();
    child<QPushButton>(wizard, "zeroSensorButton")->click();
    if (!QTest::qWaitFor([&] { return child<QLabel>(wizard, "checkZero")->text().contains(QStringLiteral("zeroed")); }, 10000)) {
        qCritical("crash child: the sensor was not zeroed");
        return 2;
    }
    child<QCheckBox>(wizard, "startPoseConfirmed")->setChecked(true);
    if (!QTest::qWaitFor([&] { return wizard->button(QWizard::CommitButton)->isEnabled(); }, 5000)) {
        qCritical("crash child: the cell check is not complete");
        return 2;
    }
    auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
    confirmUntilTheTrialToEnd(*wizard, *run, window->cellSession().virtualCell());
    wizard->next();
    return app.exec(); // until SIGKILL or SIGTERM
}

} // namespace

class TestStudioCrashResume : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_crash_resume"));
        QVERIFY(_dir.isValid());
    }

    void killedStudioProcessIsOfferedForResumeAndCompletes() { endMidCampaignThenResume("killed", false); }

    void terminatedStudioProcessQuitsInOrderAndResumes() { endMidCampaignThenResume("terminated", true); }

private:
    /// A Studio child runs the campaign; once k trials are committed and the next one has started
    /// it gets SIGTERM (`terminate`) or SIGKILL; then another Studio resumes the campaign to its end.
    void endMidCampaignThenResume(const char* name, bool terminate) {
        const QString folder = _dir.filePath(QLatin1String(name));
        snapid::project::Project::create(folder.toStdString(), "crash");
        const fs::path dataset = fs::path(folder.toStdString()) / "datasets" / kDatasetName;

        QProcess studio;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QLatin1String(kChildProjectVariable), folder);
        environment.insert(QLatin1String(kChildSettingsVariable), _dir.filePath(QStringLiteral("child-settings-") + QLatin1String(name)));
        studio.setProcessEnvironment(environment);
        studio.setProcessChannelMode(QProcess::ForwardedErrorChannel); // stdout: the child's announcement
        studio.start(QCoreApplication::applicationFilePath(), {});
        QVERIFY2(studio.waitForStarted(10000), qPrintable(studio.errorString()));

        // Ended inside trial k+1's motion: the child has said the trial started, and it runs 16 s.
        QByteArray said;
        QTRY_VERIFY_WITH_TIMEOUT((said += studio.readAllStandardOutput()).contains(kKilledTrialStarted) ||
                                     studio.state() == QProcess::NotRunning, 60000);
        QCOMPARE(studio.state(), QProcess::Running);
        QTRY_COMPARE_WITH_TIMEOUT(committedIds(dataset).size(), std::size_t(kTrialsBeforeKill), 10000);
        if (terminate) {
            studio.terminate(); // SIGTERM: the trial under way is stopped, the Studio quits in order
            QVERIFY(studio.waitForFinished(20000));
            QCOMPARE(studio.exitStatus(), QProcess::NormalExit);
            QCOMPARE(studio.exitCode(), 0);
        } else {
            studio.kill(); // SIGKILL
            QVERIFY(studio.waitForFinished(5000));
            QCOMPARE(studio.exitStatus(), QProcess::CrashExit);
        }

        // What the ended Studio left: every committed trial, byte for byte.
        const snapid::Dataset before = snapid::loadDataset(dataset);
        const std::size_t recorded = before.trials.size();
        QCOMPARE(recorded, std::size_t(kTrialsBeforeKill)); // the trial in motion is not written
        std::map<std::string, std::string> assemblyCsv;
        for (const auto& t : before.trials) assemblyCsv[t.id] = readAll(dataset / "trials" / (t.id + "_assembly.csv"));

        // Reopening the project offers the campaign; Yes opens the wizard at the Run page.
        dialogs().clear();
        dialogs().setAnswer(QMessageBox::Yes);
        auto window = snapid::test::openCollectionWindow(folder);
        QVERIFY(window);
        QVERIFY(dialogs().waitForDialog(10000));
        const QString offer = dialogs().seen().first().text;
        QVERIFY2(offer.contains(QStringLiteral("%1 of %2").arg(recorded).arg(kPlannedTrials)), qPrintable(offer));
        CollectionWizard* wizard = snapid::test::findCollectionWizard(*window);
        QVERIFY(wizard);
        QCOMPARE(wizard->currentId(), int(CollectionWizard::RunPageId));
        auto* run = child<CollectionRunPage>(wizard, "collectionRunPage");
        for (std::size_t k = recorded; k < std::size_t(kPlannedTrials); ++k) {
            QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::WaitingForOutcome, 15000);
            child<QPushButton>(wizard, "collectionConfirm")->click();
        }
        QTRY_VERIFY_WITH_TIMEOUT(run->state() == State::Finished, 10000);

        // Nothing lost (the killed Studio's trials unchanged), nothing doubled (each id once).
        const snapid::Dataset after = snapid::loadDataset(dataset);
        QCOMPARE(after.trials.size(), std::size_t(kPlannedTrials));
        std::set<std::string> ids;
        for (const auto& t : after.trials) {
            ids.insert(t.id);
            QVERIFY2(fs::exists(dataset / snapid::trialSnapshotFile(t.id)), t.id.c_str());
        }
        QCOMPARE(ids, (std::set<std::string>{"t0001", "t0002", "t0003", "t0004", "t0005"}));
        for (const auto& [id, csv] : assemblyCsv) QCOMPARE(readAll(dataset / "trials" / (id + "_assembly.csv")), csv);
        wizard->close();
    }

    QTemporaryDir _dir;
};

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsSet(kChildProjectVariable)) return runCampaignUntilKilled(argc, argv);
    QApplication app(argc, argv);
    TestStudioCrashResume test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_studio_crash_resume.moc"
