// SPDX-License-Identifier: Apache-2.0
// OpenCV frames to QImage: the one place colour order and ownership are settled.
#pragma once

#include <QImage>
#include <QString>

#include <opencv2/core/mat.hpp>

namespace snapid::widgets {

/// Converts a captured frame (8-bit BGR, BGRA or grey, as cv::VideoCapture gives them) to an
/// RGB888 QImage that owns its pixels (a deep copy: the capture reuses its buffer for the next
/// frame). Returns a null image and sets `error` for any other format.
QImage frameToImage(const cv::Mat& frame, QString* error = nullptr);

/// The reverse, for tests and writers: an 8-bit BGR cv::Mat copy of `image`.
cv::Mat imageToBgrFrame(const QImage& image);

} // namespace snapid::widgets
