// Not a test: the Studio's speed figures (docs/performance.md).
//  1. start to a usable window: the real binary, process start to the first frame shown with the
//     event loop idle (--exit-when-ready), wall clock measured here, 5 runs;
//  2. the GUI thread's worst stall (GuiStallMonitor) while one virtual trial runs in the window.
// Run under a display: xvfb-run -a -s "-screen 0 1600x1000x24" build/<dir>/tests/studio/bench_studio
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
    QTemporaryDir dir;
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir.path());
    QCoreApplication::setOrganizationName(QStringLiteral("SnapIDBench"));

    std::vector<double> wall_ms, inProcess_ms;
    for (int run = 0; run < 5; ++run) {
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
    std::sort(wall_ms.begin(), wall_ms.end());
    std::sort(inProcess_ms.begin(), inProcess_ms.end());
    std::printf("start to usable window (process start -> first frame, event loop idle), 5 runs:\n");
    std::printf("  wall clock: min %.0f ms, median %.0f ms, max %.0f ms\n", wall_ms.front(), wall_ms[2], wall_ms.back());
    std::printf("  from main(): min %.0f ms, median %.0f ms\n", inProcess_ms.front(), inProcess_ms[2]);

    snapid::studio::MainWindow window;
    window.show();
    QSignalSpy shown(&window, &snapid::studio::MainWindow::firstFrameShown);
    if (!shown.wait(10000)) return 1;
    QTest::qWait(500);
    window.stallMonitor().reset();
    QSignalSpy finished(&window.cellSession(), &snapid::studio::CellSession::trialFinished);
    QElapsedTimer trialClock;
    trialClock.start();
    window.runOneTrial();
    if (!finished.wait(60000)) return 1;
    std::printf("GUI thread during one virtual trial (%.1f s, live views at 30 Hz):\n", trialClock.elapsed() / 1000.0);
    std::printf("  GuiStallMonitor: max lateness %.1f ms, %d ticks over %.0f ms of %d\n",
                window.stallMonitor().maxLateness_ms(), window.stallMonitor().stallCount(),
                snapid::studio::GuiStallMonitor::kStallThreshold_ms, window.stallMonitor().tickCount());
    return 0;
}
