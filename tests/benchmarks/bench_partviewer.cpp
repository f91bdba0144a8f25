// SPDX-License-Identifier: Apache-2.0
// Frames per second of the 3-D part viewer at 1280 x 800, every overlay on and the joints changing
// each frame (as with live cell data). Not a test: run it by hand under a display, e.g.
//   xvfb-run -a -s "-screen 0 1600x1000x24" build/release/tests/widgets/partviewer/bench_partviewer
// With Xvfb, OpenGL is Mesa's software renderer (llvmpipe). Figures: docs/performance.md.
#include "partviewer/PartViewerGlView.h"
#include "partviewer/PartViewerWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

using namespace snapid::widgets::partviewer;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    PartViewerWidget viewer;
    viewer.resize(1280, 800);
    viewer.show();
    if (!viewer.hasGl()) {
        std::fprintf(stderr, "bench_partviewer: no OpenGL: %s\n", qPrintable(viewer.glUnavailableReason()));
        return 1;
    }
    QSignalSpy loaded(&viewer, &PartViewerWidget::robotLoadFinished);
    if (!viewer.robotLoaded() && !loaded.wait(10000)) return 1;

    const auto start = viewer.scene().placement().startPose();
    std::vector<snapid::cell::TaskPose> path{start};
    for (int i = 1; i <= 4; ++i) {
        auto p = start;
        p.position_mm.z() -= 3.0 * i;
        path.push_back(p);
    }
    viewer.setRecoveryPath(path);
    viewer.setMeasuredWrench({2.0, -1.0, 25.0, 0.0, 0.0, 0.0});
    viewer.setHookStates(std::vector<snapid::cell::HookContactState>(4));
    viewer.viewIso();

    auto* gl = viewer.glView();
    int frames = 0;
    const int warmup = 5;
    QElapsedTimer clock;
    std::clock_t cpuStart = 0;
    const double measure_s = 4.0;
    const auto q0 = viewer.scene().jointAngles();
    QObject::connect(gl, &PartViewerGlView::frameShown, &app, [&] {
        ++frames;
        if (frames == warmup) {
            clock.start();
            cpuStart = std::clock();
        }
        if (frames > warmup && clock.elapsed() >= measure_s * 1000.0) {
            app.quit();
            return;
        }
        auto q = q0;
        q[0] += 0.02 * std::sin(0.1 * frames);
        viewer.setJointAngles(q); // a live update: the next frame is drawn at once
    });
    gl->scheduleFrame();
    QTimer::singleShot(60000, &app, &QApplication::quit);
    app.exec();
    const double seconds = clock.elapsed() / 1000.0;
    // CPU seconds of this process (all threads, llvmpipe's included) per frame: less sensitive to a
    // busy machine than the wall-clock rate (the X server's own work is not in it).
    const double cpu_s = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
    const QByteArray renderer = gl->rendererName().toLatin1();
    std::printf("bench_partviewer: %d frames in %.2f s = %.1f fps at %dx%d, %.1f ms CPU per frame "
                "(GL_RENDERER: %s, %d MSAA samples)\n",
                frames - warmup, seconds, (frames - warmup) / seconds, gl->width(), gl->height(),
                1000.0 * cpu_s / std::max(1, frames - warmup), renderer.isEmpty() ? "?" : renderer.constData(),
                gl->samples());
    return 0;
}
