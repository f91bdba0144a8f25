// SPDX-License-Identifier: Apache-2.0
#include "TestVideo.h"

#include "camera/FrameConversion.h"

#include <QPainter>

#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdlib>

namespace snapid::test {

namespace {
constexpr int kBaseWidth_px = 160; // pattern coordinates are for this width, scaled to the size
double unit(const QSize& size) { return double(size.width()) / kBaseWidth_px; }
} // namespace

QPoint TestVideoPattern::markerCentre() const {
    const double u = unit(size);
    return {int(std::lround(20 * u)), int(std::lround(20 * u))};
}

QPoint TestVideoPattern::squareCentre(int frame) const {
    const double u = unit(size);
    return {int(std::lround((50 + 4 * frame) * u)), int(std::lround(70 * u))};
}

QImage TestVideoPattern::frame(int k) const {
    const double u = unit(size);
    QImage image(size, QImage::Format_RGB888);
    image.fill(QColor::fromRgb(kBackground));
    QPainter painter(&image);
    const int half = int(std::lround(12 * u));
    const QPoint marker = markerCentre();
    painter.fillRect(QRect(marker.x() - half, marker.y() - half, 2 * half, 2 * half), QColor::fromRgb(kMarker));
    const int squareHalf = int(std::lround(10 * u));
    const QPoint square = squareCentre(k);
    painter.fillRect(QRect(square.x() - squareHalf, square.y() - squareHalf, 2 * squareHalf, 2 * squareHalf),
                     QColor::fromRgb(kSquare));
    // A caption below the checked area, so that a screenshot says what it shows.
    QFont font = painter.font();
    font.setPixelSize(std::max(6, int(std::lround(9 * u))));
    painter.setFont(font);
    painter.setPen(Qt::white);
    painter.drawText(QRect(0, int(std::lround(88 * u)), size.width(), int(std::lround(30 * u))), Qt::AlignCenter,
                     QStringLiteral("SnapID test video, frame %1").arg(k));
    return image;
}

int TestVideoPattern::frameIndexOf(const QImage& image) const {
    if (image.size() != size) return -1;
    // The green run along the square's row: its middle says where the square is.
    const int y = squareCentre(0).y();
    int first = -1, last = -1;
    for (int x = 0; x < image.width(); ++x) {
        if (coloursClose(image.pixel(x, y), kSquare, 60)) {
            if (first < 0) first = x;
            last = x;
        }
    }
    if (first < 0) return -1;
    const double middle = (first + last) / 2.0;
    const int k = int(std::lround((middle / unit(size) - 50.0) / 4.0));
    return (k >= 0 && k < kMaxFrames) ? k : -1;
}

QString writeTestVideo(const QString& path, const TestVideoPattern& pattern, int frames, double rate_hz) {
    cv::VideoWriter writer;
    if (!writer.open(path.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), rate_hz,
                     cv::Size(pattern.size.width(), pattern.size.height()), true))
        return QStringLiteral("cannot write the test video %1").arg(path);
    for (int k = 0; k < frames; ++k) writer.write(snapid::widgets::imageToBgrFrame(pattern.frame(k)));
    writer.release();
    return {};
}

bool coloursClose(QRgb a, QRgb b, int tolerance) {
    return std::abs(qRed(a) - qRed(b)) <= tolerance && std::abs(qGreen(a) - qGreen(b)) <= tolerance &&
           std::abs(qBlue(a) - qBlue(b)) <= tolerance;
}

} // namespace snapid::test
