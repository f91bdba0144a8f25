// SPDX-License-Identifier: Apache-2.0
// The running Studio in Japanese: a plan's steps, the limit names and --help, the run steps as
// the user reads the offset, the log lines, a dataset read error in the log, and the run dock's
// status.
#include "TranslationFixtures.h"

#include "CoreMessageText.h"
#include "LanguageSetting.h"
#include "MessageLog.h"
#include "StudioTranslations.h"
#include "TrainedGridProject.h"
#include "workflows/run/RunPanel.h"

#include "common/MotionPlanText.h"
#include "common/SafetyLimitText.h"
#include "CellSession.h"
#include "cell/VirtualCell.h"
#include "method/MessageCatalogue.h"
#include "method/RecoveryPlanner.h"

#include <QDirIterator>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

using snapid::studio::MainWindow;
using snapid::studio::StudioTranslations;
using snapid::test::containsJapanese;

class TestStudioTranslationsRun : public snapid::test::StudioTranslationsTestBase {
    Q_OBJECT
private slots:
    void initTestCase() { setUpSuite(QStringLiteral("tst_studio_translations_run"), true); }
    void init() { resetSettings(); }

    void runTextsLimitNamesAndHelpAreJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        // A recovery plan's steps (core writes them in English for the logs).
        const QStringList steps = snapid::widgets::motionPlanText(snapid::planRecovery(2, 4.85, snapid::RecoverySettings{}));
        QCOMPARE(steps.size(), 3);
        for (const QString& step : steps) QVERIFY2(containsJapanese(step), qPrintable(step));
        QCOMPARE(steps.front(), QStringLiteral("-z 方向に 4.85 mm 退避して開始高さに戻る"));
        // The safety limits by name, not by key.
        QCOMPARE(snapid::widgets::safetyLimitName(QStringLiteral("abortForce_N")), QStringLiteral("中断する力 |F|"));
        QCOMPARE(snapid::widgets::safetyLimitName(QStringLiteral("backOff_mm")), QStringLiteral("中断後の退避距離"));
        // --help.
        const auto help = snapid::studio::parseStudioCommandLine({QStringLiteral("snapid-studio"), QStringLiteral("--help")});
        QVERIFY(help.exitNow);
        QVERIFY2(help.output.contains(QStringLiteral("プロジェクトフォルダ DIR を開きます")), qPrintable(help.output));
    }

    void runStepsNameTheOffsetAsTheUserReadsIt() {
        // English (no translation installed): the core's line, dθz and degrees as the docs write them.
        snapid::cell::RecoveryStep approach;
        approach.kind = snapid::cell::RecoveryStepKind::Approach;
        approach.description = snapid::formatMessage("run.approach", {"+1.50", "-1.50"});
        QCOMPARE(snapid::studio::recoveryStepText(approach), QStringLiteral("start pose with offset dx +1.50 mm, dθz -1.50°"));
        const QStringList steps = snapid::widgets::motionPlanText(snapid::planRecovery(7, 4.85, snapid::RecoverySettings{}));
        QCOMPARE(steps.at(1), QStringLiteral("correct the offset: -1.00 mm in x, +1.00° about z"));
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        QCOMPARE(snapid::studio::recoveryStepText(approach), QStringLiteral("オフセット dx +1.50 mm、dθz -1.50° の開始姿勢"));
        // A run log written before the wording changed still reads in Japanese (an earlier run's plan).
        const QString logged = snapid::studio::coreMessageText("correct the offset: -1.00 mm in x, +1.00 deg about z");
        QVERIFY2(logged.endsWith(QStringLiteral("x 方向 -1.00 mm、z 軸回り +1.00°")), qPrintable(logged));
        QCOMPARE(snapid::studio::coreMessageText("start pose with offset dx +1.50 mm, dtheta_z -1.50 deg"),
                 QStringLiteral("オフセット dx +1.50 mm、dθz -1.50° の開始姿勢"));
    }

    void studioLogLinesComeInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        auto window = openWindow();
        QVERIFY(window);
        const auto logged = [&](const QString& text) {
            for (const auto& entry : window->messageLog().entries())
                if (entry.text.contains(text)) return true;
            return false;
        };
        QVERIFY2(QTest::qWaitFor([&] { return logged(QStringLiteral("仮想セル")); }), "no Japanese cell line in the log");
        QVERIFY(QTest::qWaitFor([&] { return logged(QStringLiteral("を起動しました")); }));
        for (const auto& entry : window->messageLog().entries())
            QVERIFY2(!entry.text.startsWith(QLatin1String("Cell: ")) && !entry.text.contains(QLatin1String(" started")),
                     qPrintable(entry.text));
    }

    void aDatasetReadErrorIsReportedInJapanese() {
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        QTemporaryDir dir;
        writeProjectWithDataset(dir.path(), QStringLiteral("broken"));
        QDirIterator csv(dir.path(), {QStringLiteral("*_assembly.csv")}, QDir::Files, QDirIterator::Subdirectories);
        QVERIFY(csv.hasNext());
        QFile file(csv.next()); // one trial's phase CSV gets a row of three columns
        QVERIFY2(file.open(QIODevice::Append), qPrintable(file.fileName()));
        file.write("0.5,1,2\n");
        file.close();
        snapid::studio::StudioOptions options;
        MainWindow window(options);
        window.setInteractive(false);
        window.openProject(dir.path());
        const auto reported = [&] {
            for (const auto& entry : window.messageLog().entries())
                if (entry.text.contains(QStringLiteral("7 列が必要ですが、3 列でした"))) return true;
            return false;
        };
        QVERIFY2(QTest::qWaitFor(reported), qPrintable(window.messageLog().entries().isEmpty()
                                                            ? QString() : window.messageLog().entries().back().text));
    }

    void theRunDockNamesTheRunStatusInJapanese() {
        QTemporaryDir dir;
        const QString project = dir.filePath(QStringLiteral("project"));
        snapid::test::createTrainedGridProject(project.toStdString(), "run ja");
        StudioTranslations translations;
        translations.install(snapid::studio::localeForLanguage(QStringLiteral("ja")));
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(project));
        window.cellSession().virtualCell().setPacing(snapid::cell::Pacing::Fast);
        window.findChild<QAction*>(QStringLiteral("runInsertionAction"))->trigger();
        auto* panel = window.findChild<QDockWidget*>(QStringLiteral("runPanel"))->findChild<snapid::studio::run::RunPanel*>();
        QVERIFY(panel);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDxSpin"))->setValue(1.5);
        panel->findChild<QDoubleSpinBox*>(QStringLiteral("runDthetaSpin"))->setValue(-1.5);
        QSignalSpy identified(panel, &snapid::studio::run::RunPanel::runIdentified);
        auto* runButton = panel->findChild<QPushButton*>(QStringLiteral("runInsertionButton"));
        QVERIFY(QTest::qWaitFor([runButton] { return runButton->isEnabled(); }, 5000));
        QTest::mouseClick(runButton, Qt::LeftButton);
        QVERIFY(identified.wait(20000));
        const auto* plan = panel->findChild<QListWidget*>(QStringLiteral("planList"));
        for (int row = 0; row < plan->count(); ++row) QVERIFY2(containsJapanese(plan->item(row)->text()), qPrintable(plan->item(row)->text()));
        QSignalSpy ended(panel, &snapid::studio::run::RunPanel::runEnded);
        QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("simulateButton")), Qt::LeftButton);
        QVERIFY(ended.wait(20000));
        // Execute says why it is off in Japanese, the status word included (the run log keeps "simulated").
        const QString why = panel->findChild<QPushButton*>(QStringLiteral("executeButton"))->toolTip();
        QVERIFY2(why.contains(QStringLiteral("（シミュレーション済み）")) && !why.contains(QLatin1String("simulated")), qPrintable(why));
    }
};

QTEST_MAIN(TestStudioTranslationsRun)
#include "tst_studio_translations_run.moc"
