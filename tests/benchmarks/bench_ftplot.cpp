// SPDX-License-Identifier: Apache-2.0
// Speed of the live F/T plot (issue 5: 6 channels at 1 kHz >= 25 fps using < 20 % of one core):
// the paint time of one frame, and the CPU share of streaming at 30 frames a second.
#include "ftplot/FtPlotWidget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QTest>

#include <cmath>
#include <ctime>

using snapid::widgets::FtPlotWidget;

namespace {

std::vector<snapid::protocol::SensorSample> samplesAt1kHz(int count, double t0) {
    std::vector<snapid::protocol::SensorSample> out(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i) {
        auto& s = out[static_cast<size_t>(i)];
        s.t_s = t0 + i * 0.001;
        for (int c = 0; c < 6; ++c)
            s.wrench[static_cast<size_t>(c)] = (c < 3 ? 20.0 : 0.5) * std::sin(3.0 * s.t_s + c) + 0.1 * std::sin(400.0 * s.t_s);
    }
    return out;
}

double processCpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

} // namespace

class BenchFtPlot : public QObject {
    Q_OBJECT
private slots:
    void paintOneFrame_6ch_1kHz_10sWindow() {
        FtPlotWidget plot;
        plot.setBufferSeconds(60);
        plot.setTimeWindowSeconds(10);
        plot.appendSamples(samplesAt1kHz(60000, 0.0)); // a full 60 s buffer
        const QSize size(1280, 700);
        QImage frame(size, QImage::Format_ARGB32_Premultiplied);
        QBENCHMARK {
            QPainter painter(&frame);
            plot.render(painter, size);
        }
    }

    // Wall time suffers from other load on a shared machine: CPU time is the figure to quote.
    void paintCpuTimePerFrame() {
        FtPlotWidget plot;
        plot.setBufferSeconds(60);
        plot.setTimeWindowSeconds(10);
        plot.appendSamples(samplesAt1kHz(60000, 0.0));
        const QSize size(1280, 700);
        QImage frame(size, QImage::Format_ARGB32_Premultiplied);
        const int frames = 50;
        const double cpu0 = processCpuSeconds();
        for (int f = 0; f < frames; ++f) {
            QPainter painter(&frame);
            plot.render(painter, size);
        }
        qInfo("paint: %.2f ms CPU per frame (1280 x 700, 6 channels, 10 000 samples each in view)",
              1000.0 * (processCpuSeconds() - cpu0) / frames);
    }

    void streamingCpuShare_30fps() {
        FtPlotWidget plot;
        plot.setBufferSeconds(60);
        plot.setTimeWindowSeconds(10);
        plot.appendSamples(samplesAt1kHz(60000, 0.0));
        const QSize size(1280, 700);
        QImage frame(size, QImage::Format_ARGB32_Premultiplied);
        // 2 s of data at 1 kHz, delivered in 33-sample batches with one frame each (30 fps).
        const int frames = 60;
        double t = 60.0;
        const double cpu0 = processCpuSeconds();
        QElapsedTimer wall;
        wall.start();
        for (int f = 0; f < frames; ++f) {
            plot.appendSamples(samplesAt1kHz(33, t));
            t += 0.033;
            QPainter painter(&frame);
            plot.render(painter, size);
        }
        const double cpu = processCpuSeconds() - cpu0;
        const double dataSeconds = frames * 0.033;
        qInfo("streaming: %d frames in %.3f s CPU (%.2f ms/frame); CPU share at 30 fps: %.1f %% of one core; "
              "frame rate the CPU allows: %.0f fps",
              frames, cpu, 1000.0 * cpu / frames, 100.0 * cpu / dataSeconds, frames / std::max(1e-9, cpu));
    }
};

QTEST_MAIN(BenchFtPlot)
#include "bench_ftplot.moc"
