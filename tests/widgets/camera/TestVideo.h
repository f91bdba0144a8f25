// SPDX-License-Identifier: Apache-2.0
// A generated test video (MJPG in .avi, written with cv::VideoWriter) whose frames say which
// frame they are: frame k has a green square at a known place, and every frame a red marker.
#pragma once

#include <QImage>
#include <QPoint>
#include <QSize>
#include <QString>

namespace snapid::test {

struct TestVideoPattern {
    QSize size{160, 120};
    /// The red marker's centre (same in every frame): RGB order survives the pipeline.
    QPoint markerCentre() const;
    /// Where frame k's green square's centre is.
    QPoint squareCentre(int frame) const;
    /// Frame k as drawn (before JPEG compression).
    QImage frame(int k) const;
    /// The frame index an image of this pattern shows (the green square's place), -1 if none.
    int frameIndexOf(const QImage& image) const;

    static constexpr int kMaxFrames = 24; ///< the square moves 4 px (at 160 wide) per frame
    static constexpr QRgb kBackground = 0xff606060;
    static constexpr QRgb kMarker = 0xffdc1e1e;
    static constexpr QRgb kSquare = 0xff1ec81e;
};

/// Writes `frames` (1..kMaxFrames) frames of the pattern as an MJPG .avi at `rate_hz`.
/// Returns an empty string, or what failed.
QString writeTestVideo(const QString& path, const TestVideoPattern& pattern, int frames, double rate_hz = 25.0);

/// True when the colours differ by at most `tolerance` in each of R, G and B.
bool coloursClose(QRgb a, QRgb b, int tolerance);

} // namespace snapid::test
