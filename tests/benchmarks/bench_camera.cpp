// SPDX-License-Identifier: Apache-2.0
// The camera's per-frame cost at 640 x 480 (the capture thread's conversion to a QImage) and the
// cost of a trial snapshot (JPEG encoding), both off the GUI thread in the Studio. Run by hand:
//   build/<dir>/tests/widgets/camera/bench_camera
#include "camera/FrameConversion.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QImageWriter>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace {

cv::Mat cameraLikeFrame(int width, int height) {
    cv::Mat frame(height, width, CV_8UC3);
    cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(255)); // no flat areas to flatter JPEG
    return frame;
}

// What the capture thread does per frame: BGR -> RGB straight into an owning QImage.
void BM_FrameToImage(benchmark::State& state) {
    const cv::Mat frame = cameraLikeFrame(int(state.range(0)), int(state.range(1)));
    for (auto _ : state) {
        QImage image = snapid::widgets::frameToImage(frame);
        benchmark::DoNotOptimize(image.constBits());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrameToImage)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMicrosecond);

// The obvious alternative, for comparison: cvtColor into a cv::Mat, then QImage(...).copy().
void BM_FrameToImageViaTwoCopies(benchmark::State& state) {
    const cv::Mat frame = cameraLikeFrame(int(state.range(0)), int(state.range(1)));
    for (auto _ : state) {
        cv::Mat rgb;
        cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
        QImage image = QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888).copy();
        benchmark::DoNotOptimize(image.constBits());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrameToImageViaTwoCopies)->Args({640, 480})->Unit(benchmark::kMicrosecond);

// A trial snapshot's JPEG (quality 90), before the atomic write.
void BM_SnapshotJpeg(benchmark::State& state) {
    const QImage image = snapid::widgets::frameToImage(cameraLikeFrame(640, 480));
    for (auto _ : state) {
        QByteArray jpeg;
        QBuffer buffer(&jpeg);
        buffer.open(QIODevice::WriteOnly);
        QImageWriter writer(&buffer, "jpg");
        writer.setQuality(90);
        writer.write(image);
        benchmark::DoNotOptimize(jpeg.constData());
    }
}
BENCHMARK(BM_SnapshotJpeg)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv); // the JPEG writer is an image format plugin
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
