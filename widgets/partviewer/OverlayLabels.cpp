// SPDX-License-Identifier: Apache-2.0
#include "partviewer/OverlayLabels.h"

#include "partviewer/PartViewerScene.h"

#include <QCoreApplication>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace snapid::widgets::partviewer {

namespace {

const QColor kForceBox(255, 255, 255, 210);
const QColor kLegendBox(255, 255, 255, 215);
const QColor kLegendText(40, 40, 45);
constexpr snapid::cell::HookPhase kPhases[] = {
    snapid::cell::HookPhase::Free,      snapid::cell::HookPhase::Entering, snapid::cell::HookPhase::Sliding,
    snapid::cell::HookPhase::Releasing, snapid::cell::HookPhase::Latched,  snapid::cell::HookPhase::OnRim};

QImage transparentImage(QSize logical, qreal dpr) {
    QImage image((QSizeF(logical) * dpr).toSize().expandedTo(QSize(1, 1)), QImage::Format_RGBA8888_Premultiplied);
    image.setDevicePixelRatio(dpr);
    image.fill(Qt::transparent);
    return image;
}

// The translation context of the hook phase names; lupdate reads it from the macro.
struct OverlayLabelsText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::partviewer::OverlayLabels)
};

// In English the names hookPhaseName() gives the cell's logs; translated for the legend.
QString hookPhaseText(snapid::cell::HookPhase phase) {
    using snapid::cell::HookPhase;
    switch (phase) {
    case HookPhase::Free: return OverlayLabelsText::tr("free");
    case HookPhase::Entering: return OverlayLabelsText::tr("entering");
    case HookPhase::Sliding: return OverlayLabelsText::tr("sliding");
    case HookPhase::Releasing: return OverlayLabelsText::tr("releasing");
    case HookPhase::Latched: return OverlayLabelsText::tr("latched");
    case HookPhase::OnRim: return OverlayLabelsText::tr("on-rim");
    }
    return QString::fromUtf8(snapid::cell::hookPhaseName(phase));
}

QString legendLine(snapid::cell::HookPhase phase) {
    return QCoreApplication::translate("snapid::widgets::partviewer::PartViewerGlView", "hook %1")
        .arg(hookPhaseText(phase));
}

} // namespace

QColor hookLegendColor(snapid::cell::HookPhase phase) {
    const Eigen::Vector4f c = hookPhaseColor(phase);
    return QColor::fromRgbF(c.x(), c.y(), c.z());
}

QColor forceLabelTextColor() { return {170, 10, 15}; }

QPointF forceLabelTopLeft(QPointF tip) { return tip + QPointF(4, -12); }

QPointF hookLegendTopLeft(QSizeF view, QSizeF legend) { return {4, view.height() - 6 - legend.height()}; }

QImage forceLabelImage(const QString& text, const QFont& font, qreal dpr) {
    QFont bold = font;
    bold.setBold(true);
    const QFontMetrics metrics(bold);
    const QSize size = metrics.size(0, text) + QSize(8, 4);
    QImage image = transparentImage(size, dpr);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.fillRect(QRect(QPoint(0, 0), size), kForceBox);
    painter.setFont(bold);
    painter.setPen(forceLabelTextColor());
    painter.drawText(QRect(QPoint(0, 0), size), Qt::AlignCenter, text);
    return image;
}

QImage hookLegendImage(const QFont& font, qreal dpr) {
    const QFontMetrics metrics(font);
    const int line = metrics.height() + 2;
    int widest = 0;
    for (const auto phase : kPhases) widest = std::max(widest, metrics.horizontalAdvance(legendLine(phase)));
    const int count = int(std::size(kPhases));
    const QSize size(line + widest + 14, line * count + 8);
    QImage image = transparentImage(size, dpr);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.fillRect(QRect(QPoint(0, 0), size), kLegendBox);
    painter.setFont(font);
    QPointF at(6, 4);
    for (const auto phase : kPhases) {
        painter.fillRect(QRectF(at + QPointF(0, 3), QSizeF(line - 6, line - 6)), hookLegendColor(phase));
        painter.setPen(kLegendText);
        painter.drawText(at + QPointF(line, line - 5), legendLine(phase));
        at.ry() += line;
    }
    return image;
}

} // namespace snapid::widgets::partviewer
