// SPDX-License-Identifier: Apache-2.0
#include "camera/FrameConversion.h"

#include <QCoreApplication>

#include <opencv2/imgproc.hpp>

namespace snapid::widgets {

QImage frameToImage(const cv::Mat& frame, QString* error) {
    int code = -1;
    if (frame.depth() == CV_8U) {
        switch (frame.channels()) {
        case 1: code = cv::COLOR_GRAY2RGB; break;
        case 3: code = cv::COLOR_BGR2RGB; break;
        case 4: code = cv::COLOR_BGRA2RGB; break;
        default: break;
        }
    }
    if (frame.empty() || frame.dims != 2 || code < 0) {
        if (error)
            *error = QCoreApplication::translate("FrameConversion",
                                                 "unsupported frame format (%1 x %2, %3 channels, depth %4)")
                         .arg(frame.cols)
                         .arg(frame.rows)
                         .arg(frame.channels())
                         .arg(frame.depth());
        return {};
    }
    // cvtColor writes straight into the QImage's own buffer: one pass, and the copy is the
    // conversion (QImage rows are 4-byte aligned, so the step is the image's, not cols * 3).
    QImage image(frame.cols, frame.rows, QImage::Format_RGB888);
    cv::Mat target(frame.rows, frame.cols, CV_8UC3, image.bits(), size_t(image.bytesPerLine()));
    cv::cvtColor(frame, target, code);
    return image;
}

cv::Mat imageToBgrFrame(const QImage& image) {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
    const cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constBits()),
                       size_t(rgb.bytesPerLine()));
    cv::Mat bgr;
    cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
    return bgr;
}

} // namespace snapid::widgets
