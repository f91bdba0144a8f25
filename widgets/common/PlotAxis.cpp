// SPDX-License-Identifier: Apache-2.0
#include "common/PlotAxis.h"

#include <QFontMetricsF>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

AxisTicks niceTicks(double lo, double hi, int maxTicks) {
    AxisTicks ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || maxTicks < 1) return ticks;
    // Heckbert's "nice numbers": the rough step rounded to 1, 2 or 5 times a power of ten.
    const double rough = (hi - lo) / maxTicks;
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    const double normalised = rough / magnitude;
    const double factor = normalised <= 1.0 ? 1.0 : normalised <= 2.0 ? 2.0 : normalised <= 5.0 ? 5.0 : 10.0;
    ticks.step = factor * magnitude;
    ticks.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9)));
    const double first = std::ceil(lo / ticks.step - 1e-9) * ticks.step;
    for (double v = first; v <= hi + 1e-9 * ticks.step; v += ticks.step) {
        ticks.values.push_back(std::abs(v) < 1e-12 * ticks.step ? 0.0 : v);
        if (ticks.values.size() > static_cast<size_t>(4 * maxTicks + 4)) break; // rounding guard
    }
    return ticks;
}

QString formatTick(double value, int decimals) {
    QString text = QString::number(value, 'f', decimals);
    if (text.startsWith(QLatin1Char('-')) && text.mid(1).toDouble() == 0.0) text.remove(0, 1);
    return text;
}

std::pair<double, double> paddedRange(double lo, double hi, double fraction) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
    if (hi < lo) std::swap(lo, hi);
    double width = hi - lo;
    if (width <= 1e-12 * std::max(1.0, std::abs(lo))) {
        const double half = std::max(0.5, 0.05 * std::abs(lo));
        return {lo - half, hi + half};
    }
    return {lo - fraction * width, hi + fraction * width};
}

PlotMapping::PlotMapping(const QRectF& pixels, double x0, double x1, double y0, double y1)
    : _pixels(pixels), _x0(x0), _x1(x1), _y0(y0), _y1(y1) {}

QMarginsF axisMargins(const QFontMetricsF& metrics, const AxisStyle& style) {
    const double line = metrics.height();
    const double left = metrics.horizontalAdvance(QStringLiteral("-0000.0")) + 8 + (style.yLabel.isEmpty() ? 0 : line + 4);
    const double bottom = style.xTickLabels ? line + 6 + (style.xLabel.isEmpty() ? 0 : line + 2) : 4;
    return {left, 6, 10, bottom};
}

namespace {

/// Fewer ticks than `maxTicks` when their labels would run together: `room(ticks)` is the space a
/// label needs between two ticks (pixels), `pixelsPerUnit` the axis' scale.
template <class Room>
AxisTicks spacedTicks(double lo, double hi, int maxTicks, double pixelsPerUnit, Room room) {
    AxisTicks ticks = niceTicks(lo, hi, maxTicks);
    for (int n = maxTicks - 1; n >= 1 && ticks.values.size() > 1 && ticks.step * pixelsPerUnit < room(ticks); --n)
        ticks = niceTicks(lo, hi, n);
    return ticks;
}

AxisTicks xTicksOf(const QFontMetricsF& fm, const PlotMapping& m, const AxisStyle& style) {
    if (style.xTicks) return *style.xTicks;
    const auto widest = [&fm](const AxisTicks& t) {
        double w = 0;
        for (double v : t.values) w = std::max(w, fm.horizontalAdvance(formatTick(v, t.decimals)));
        return w + fm.height() / 2;
    };
    return spacedTicks(m.xMin(), m.xMax(), style.maxXTicks, m.pixels().width() / (m.xMax() - m.xMin()), widest);
}
AxisTicks yTicksOf(const QFontMetricsF& fm, const PlotMapping& m, const AxisStyle& style) {
    if (style.yTicks) return *style.yTicks;
    return spacedTicks(m.yMin(), m.yMax(), style.maxYTicks, m.pixels().height() / (m.yMax() - m.yMin()),
                       [&fm](const AxisTicks&) { return fm.height(); });
}

/// The rectangle of `text` written with its baseline starting at `baseline`.
QRectF textRect(const QFontMetricsF& fm, QPointF baseline, const QString& text) {
    return QRectF(baseline.x(), baseline.y() - fm.ascent(), fm.horizontalAdvance(text), fm.height());
}

} // namespace

std::vector<AxisLabel> axisLabels(const QFontMetricsF& fm, const PlotMapping& m, const AxisStyle& style) {
    std::vector<AxisLabel> labels;
    if (!m.isValid()) return labels;
    const QRectF r = m.pixels();
    if (style.xTickLabels) {
        const AxisTicks xt = xTicksOf(fm, m, style);
        for (double x : xt.values) {
            const QString text = formatTick(x, xt.decimals);
            const double w = fm.horizontalAdvance(text);
            labels.push_back({textRect(fm, QPointF(m.toPixelX(x) - w / 2, r.bottom() + 4 + fm.ascent()), text), text});
        }
    }
    const AxisTicks yt = yTicksOf(fm, m, style);
    for (double y : yt.values) {
        const QString text = formatTick(y, yt.decimals);
        const QPointF baseline(r.left() - 6 - fm.horizontalAdvance(text), m.toPixelY(y) + fm.ascent() / 2 - 1);
        labels.push_back({textRect(fm, baseline, text), text});
    }
    if (style.xTickLabels && !style.xLabel.isEmpty()) {
        const double w = fm.horizontalAdvance(style.xLabel);
        labels.push_back(
            {textRect(fm, QPointF(r.center().x() - w / 2, r.bottom() + 6 + fm.height() + fm.ascent()), style.xLabel),
             style.xLabel});
    }
    if (!style.yLabel.isEmpty()) {
        // Never longer than the plot is high: stacked plots' titles would run into each other.
        const QString label = fm.elidedText(style.yLabel, Qt::ElideRight, r.height());
        const double w = fm.horizontalAdvance(label);
        const double baselineX = r.left() - fm.horizontalAdvance(QStringLiteral("-0000.0")) - 10;
        // Turned a quarter to the left: the ascent lies left of the baseline, the text runs upwards.
        labels.push_back({QRectF(baselineX - fm.ascent(), r.center().y() - w / 2, fm.height(), w), label, true});
    }
    return labels;
}

void drawAxes(QPainter& painter, const PlotMapping& m, const AxisStyle& style) {
    if (!m.isValid()) return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false); // axis-parallel lines: sharp and fast
    const QRectF r = m.pixels();
    const QFontMetricsF fm(painter.font());
    const AxisTicks xt = xTicksOf(fm, m, style);
    const AxisTicks yt = yTicksOf(fm, m, style);
    if (style.grid) {
        painter.setPen(QPen(QColor(228, 228, 228), 0));
        for (double x : xt.values) painter.drawLine(QPointF(m.toPixelX(x), r.top()), QPointF(m.toPixelX(x), r.bottom()));
        for (double y : yt.values) painter.drawLine(QPointF(r.left(), m.toPixelY(y)), QPointF(r.right(), m.toPixelY(y)));
        if (m.yMin() < 0 && m.yMax() > 0) { // the zero line stands out a little
            painter.setPen(QPen(QColor(190, 190, 190), 0));
            painter.drawLine(QPointF(r.left(), m.toPixelY(0)), QPointF(r.right(), m.toPixelY(0)));
        }
    }
    painter.setPen(QPen(QColor(90, 90, 90), 0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(r);
    for (double x : xt.values) painter.drawLine(QPointF(m.toPixelX(x), r.bottom()), QPointF(m.toPixelX(x), r.bottom() + 4));
    for (double y : yt.values) painter.drawLine(QPointF(r.left() - 4, m.toPixelY(y)), QPointF(r.left(), m.toPixelY(y)));
    painter.setPen(QColor(50, 50, 50));
    for (const AxisLabel& label : axisLabels(fm, m, style)) {
        if (!label.vertical) {
            painter.drawText(QPointF(label.rect.left(), label.rect.top() + fm.ascent()), label.text);
            continue;
        }
        painter.save();
        painter.translate(label.rect.left() + fm.ascent(), label.rect.bottom());
        painter.rotate(-90);
        painter.drawText(QPointF(0, 0), label.text);
        painter.restore();
    }
    painter.restore();
}

} // namespace snapid::widgets
