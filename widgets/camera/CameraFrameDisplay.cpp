// SPDX-License-Identifier: Apache-2.0
#include "camera/CameraFrameDisplay.h"

#include <QPainter>

namespace snapid::widgets {

CameraFrameDisplay::CameraFrameDisplay(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("cameraFrame"));
    setAttribute(Qt::WA_OpaquePaintEvent); // paintEvent fills every pixel
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CameraFrameDisplay::setFrame(const QImage& frame) {
    _frame = frame;
    update();
}

void CameraFrameDisplay::setPlaceholderText(const QString& text) {
    _placeholder = text;
    if (_frame.isNull()) update();
}

QRect CameraFrameDisplay::frameRect() const {
    if (_frame.isNull()) return {};
    const QSize fitted = _frame.size().scaled(size(), Qt::KeepAspectRatio);
    return QRect(QPoint((width() - fitted.width()) / 2, (height() - fitted.height()) / 2), fitted);
}

QSize CameraFrameDisplay::sizeHint() const {
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    return {em * 32, em * 24}; // 4:3, the usual camera shape
}

QSize CameraFrameDisplay::minimumSizeHint() const {
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    return {em * 8, em * 6};
}

void CameraFrameDisplay::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), palette().color(QPalette::Shadow));
    if (_frame.isNull()) {
        painter.setPen(palette().color(QPalette::BrightText));
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, _placeholder);
        return;
    }
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(frameRect(), _frame);
}

} // namespace snapid::widgets
