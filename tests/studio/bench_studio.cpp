// SPDX-License-Identifier: Apache-2.0
// Not a test: the Studio's speed figures (docs/performance.md).
//  1. start to a usable window: the real binary, process start to the first frame shown with the
//     event loop idle (--exit-when-ready), wall clock measured here, 5 runs;
//  2. the GUI thread's worst stall (GuiStallMonitor) while one virtual trial runs in the window.
// Run under a display: xvfb-run -a -s "-screen 0 1600x1000x24" build/<dir>/tests/studio/bench_studio
// Options: --cell FILE (a described cell, e.g. the emulated one: start `snapid emulate ur3
// --powered-on` first), --trials N (trials in a row, default 1), --no-startup (skip part 1).
#include "GuiTestBase.h"

#include "MainWindow.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QString cell = QStringLiteral("virtual");
    int trials = 1;
    bool startup = true;
    const QStringList args = QCoreApplication::arguments();
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--cell") && i + 1 < args.size()) cell = args[++i];
        else if (args[i] == QLatin1String("--trials") && i + 1 < args.size()) trials = std::max(1, args[++i].toInt());
        else if (args[i] == QLatin1String("--no-startup")) startup = false;
        else {
            std::fprintf(stderr, "bench_studio: unknown argument %s\n", qPrintable(args[i]));
            return 2;
        }
    }
    QTemporaryDir dir;
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QCoreApplication::setOrganizationName(QStringLiteral("SnapIDBench"));

    std::vector<double> wall_ms, inProcess_ms;
    for (int run = 0; startup && run < 5; ++run) {
        QProcess process;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
        process.setProcessEnvironment(env);
        QElapsedTimer clock;
        clock.start();
        process.start(QStringLiteral(SNAPID_STUDIO), {QStringLiteral("--exit-when-ready")});
        if (!process.waitForReadyRead(30000)) {
            std::fprintf(stderr, "bench_studio: the Studio did not report ready\n");
            return 1;
        }
        wall_ms.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
        const QByteArray line = process.readAllStandardOutput();
        inProcess_ms.push_back(line.split(' ').value(2).toDouble());
        process.waitForFinished(10000);
    }
    if (startup) {
        std::sort(wall_ms.begin(), wall_ms.end());
        std::sort(inProcess_ms.begin(), inProcess_ms.end());
        std::printf("start to usable window (process start -> first frame, event loop idle), 5 runs:\n");
        std::printf("  wall clock: min %.0f ms, median %.0f ms, max %.0f ms\n", wall_ms.front(), wall_ms[2], wall_ms.back());
        std::printf("  from main(): min %.0f ms, median %.0f ms\n", inProcess_ms.front(), inProcess_ms[2]);
    }

    snapid::studio::StudioOptions options;
    options.cell = cell;
    snapid::studio::MainWindow window(options);
    window.show();
    QSignalSpy shown(&window, &snapid::studio::MainWindow::firstFrameShown);
    if (!shown.wait(10000)) return 1;
    auto& session = window.cellSession();
    if (session.isConnecting()) {
        QSignalSpy connecting(&session, &snapid::studio::CellSession::connectingChanged);
        if (!connecting.wait(30000) || !session.robotConnected()) {
            std::fprintf(stderr, "bench_studio: the cell %s did not connect: %s\n", qPrintable(cell),
                         qPrintable(session.lastError()));
            return 1;
        }
    }
    QTest::qWait(500);
    window.stallMonitor().reset();
    QSignalSpy finished(&session, &snapid::studio::CellSession::trialFinished);
    QElapsedTimer trialClock;
    trialClock.start();
    int failed = 0;
    for (int t = 0; t < trials; ++t) {
        if (!window.runOneTrial()) return 1;
        if (!finished.wait(120000)) return 1;
        const auto result = finished.takeFirst().at(0).value<snapid::studio::TrialRunResult>();
        if (result.end != snapid::studio::TrialRunResult::End::Completed) {
            ++failed;
            std::fprintf(stderr, "bench_studio: trial %d: %s\n", t + 1, qPrintable(result.message));
        }
        QTest::qWait(200); // the window takes the trial in, as after a user's click
    }
    const auto worst = window.stallMonitor().worstStall();
    std::printf("GUI thread during %d trial(s) on the %s cell (%.1f s, %d not completed, live views at 30 Hz):\n", trials,
                qPrintable(cell), trialClock.elapsed() / 1000.0, failed);
    std::printf("  GuiStallMonitor: max lateness %.1f ms, %d ticks over %.0f ms of %d\n",
                window.stallMonitor().maxLateness_ms(), window.stallMonitor().stallCount(),
                snapid::studio::GuiStallMonitor::kStallThreshold_ms, window.stallMonitor().tickCount());
    std::printf("  worst tick: GUI thread CPU %.1f ms, %ld waits, %ld preemptions\n", worst.cpu_ms, worst.waits,
                worst.preemptions);
    return 0;
}
