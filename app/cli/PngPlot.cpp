// SPDX-License-Identifier: Apache-2.0
#include "PngPlot.h"

#include "method/State.h"
#include "method/StatePalette.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace snapid::cli {

QColor stateColor(int state) {
    const Rgb c = stateRgb(state);
    return QColor(c.r, c.g, c.b);
}

PngPlot::PngPlot(QImage& canvas, QRectF area, QString title, QString xLabel, QString yLabel)
    : _canvas(canvas), _area(area), _title(std::move(title)), _xLabel(std::move(xLabel)), _yLabel(std::move(yLabel)) {
    _plot = _area.adjusted(62, 28, -12, -42);
}

void PngPlot::setRange(double x0, double x1, double y0, double y1) {
    _x0 = x0;
    _x1 = x1 > x0 ? x1 : x0 + 1;
    _y0 = y0;
    _y1 = y1 > y0 ? y1 : y0 + 1;
}

void PngPlot::fitRange(const std::vector<double>& xs, const std::vector<double>& ys) {
    if (xs.empty() || ys.empty()) return;
    const auto [xmin, xmax] = std::minmax_element(xs.begin(), xs.end());
    const auto [ymin, ymax] = std::minmax_element(ys.begin(), ys.end());
    const double mx = 0.05 * (*xmax - *xmin + 1e-12), my = 0.05 * (*ymax - *ymin + 1e-12);
    setRange(*xmin - mx, *xmax + mx, *ymin - my, *ymax + my);
}

QPointF PngPlot::map(double x, double y) const {
    return {_plot.left() + (x - _x0) / (_x1 - _x0) * _plot.width(),
            _plot.bottom() - (y - _y0) / (_y1 - _y0) * _plot.height()};
}

namespace {

// Tick step of about `target` ticks: 1, 2 or 5 times a power of ten.
double niceStep(double span, int target) {
    const double raw = span / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10 * p;
}

} // namespace

void PngPlot::drawAxes() {
    QPainter p(&_canvas);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(60, 60, 60), 1));
    p.drawRect(_plot);
    QFont f = p.font();
    f.setPixelSize(11);
    p.setFont(f);
    const double sx = niceStep(_x1 - _x0, 6), sy = niceStep(_y1 - _y0, 5);
    for (double x = std::ceil(_x0 / sx) * sx; x <= _x1 + 1e-12; x += sx) {
        const QPointF a = map(x, _y0);
        p.setPen(QColor(225, 225, 225));
        p.drawLine(QPointF(a.x(), _plot.top()), QPointF(a.x(), _plot.bottom()));
        p.setPen(QColor(60, 60, 60));
        p.drawText(QRectF(a.x() - 30, _plot.bottom() + 2, 60, 14), Qt::AlignCenter, QString::number(x, 'g', 4));
    }
    for (double y = std::ceil(_y0 / sy) * sy; y <= _y1 + 1e-12; y += sy) {
        const QPointF a = map(_x0, y);
        p.setPen(QColor(225, 225, 225));
        p.drawLine(QPointF(_plot.left(), a.y()), QPointF(_plot.right(), a.y()));
        p.setPen(QColor(60, 60, 60));
        p.drawText(QRectF(_plot.left() - 60, a.y() - 7, 56, 14), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(std::abs(y) < 1e-12 ? 0.0 : y, 'g', 4));
    }
    f.setPixelSize(13);
    p.setFont(f);
    p.drawText(QRectF(_plot.left(), _area.top() + 4, _plot.width(), 20), Qt::AlignCenter, _title);
    f.setPixelSize(12);
    p.setFont(f);
    p.drawText(QRectF(_plot.left(), _plot.bottom() + 18, _plot.width(), 18), Qt::AlignCenter, _xLabel);
    p.save();
    p.translate(_area.left() + 12, _plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-_plot.height() / 2, -10, _plot.height(), 18), Qt::AlignCenter, _yLabel);
    p.restore();
}

void PngPlot::drawCurve(const std::vector<double>& xs, const std::vector<double>& ys, QColor color, double width) {
    if (xs.size() < 2) return;
    QPainter p(&_canvas);
    p.setRenderHint(QPainter::Antialiasing);
    p.setClipRect(_plot);
    QPainterPath path(map(xs[0], ys[0]));
    for (size_t i = 1; i < xs.size() && i < ys.size(); ++i) path.lineTo(map(xs[i], ys[i]));
    p.setPen(QPen(color, width));
    p.drawPath(path);
}

void PngPlot::drawPoint(double x, double y, QColor color, double radius, bool ring) {
    QPainter p(&_canvas);
    p.setRenderHint(QPainter::Antialiasing);
    p.setClipRect(_plot);
    const QPointF c = map(x, y);
    if (ring) {
        p.setPen(QPen(QColor(0, 0, 0), 1.2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(c, radius + 2.5, radius + 2.5);
    }
    p.setPen(QPen(color.darker(130), 0.8));
    p.setBrush(color);
    p.drawEllipse(c, radius, radius);
}

void PngPlot::drawRegions(const std::vector<std::vector<double>>& side, const std::vector<std::vector<double>>& margin,
                          QColor pos, QColor neg) {
    if (side.empty() || side.front().empty()) return;
    const int ny = static_cast<int>(side.size()), nx = static_cast<int>(side.front().size());
    const auto at = [](const std::vector<std::vector<double>>& g, int r, int c) {
        return g[static_cast<size_t>(r)][static_cast<size_t>(c)];
    };
    // One pixel per grid cell, scaled onto the plot: no seams between cells.
    QImage cells(nx, ny, QImage::Format_ARGB32);
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            QColor col = at(side, r, c) > 0 ? pos : neg;
            // Inside the margins |f| <= 1 stronger than beyond them.
            col.setAlpha(std::abs(at(margin, r, c)) <= 1.0 ? 110 : 50);
            cells.setPixelColor(c, ny - 1 - r, col);
        }
    QPainter p(&_canvas);
    p.setClipRect(_plot);
    p.drawImage(_plot, cells);
    // The boundary: cells whose side differs from a neighbour's.
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(40, 40, 40, 200));
    const double cw = _plot.width() / nx, ch = _plot.height() / ny;
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            const bool here = at(side, r, c) > 0;
            const bool right = c + 1 < nx && (at(side, r, c + 1) > 0) != here;
            const bool up = r + 1 < ny && (at(side, r + 1, c) > 0) != here;
            if (right || up)
                p.drawEllipse(QPointF(_plot.left() + (c + 1) * cw, _plot.bottom() - (r + 1) * ch), 0.9, 0.9);
        }
}

void PngPlot::drawVerticalMarker(double x, QColor color, const QString& label) {
    QPainter p(&_canvas);
    const QPointF a = map(x, _y1);
    p.setPen(QPen(color, 1, Qt::DashLine));
    p.drawLine(QPointF(a.x(), _plot.top()), QPointF(a.x(), _plot.bottom()));
    QFont f = p.font();
    f.setPixelSize(11);
    p.setFont(f);
    p.drawText(QPointF(a.x() + 3, _plot.top() + 12), label);
}

void drawStateLegend(QImage& canvas, const std::vector<int>& states, QPointF topLeft) {
    QPainter p(&canvas);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f = p.font();
    f.setPixelSize(12);
    p.setFont(f);
    double y = topLeft.y();
    for (int s : states) {
        p.setPen(Qt::NoPen);
        p.setBrush(stateColor(s));
        p.drawEllipse(QPointF(topLeft.x() + 6, y + 6), 5, 5);
        p.setPen(QColor(30, 30, 30));
        p.drawText(QPointF(topLeft.x() + 16, y + 10), QString::fromStdString(stateLabel(s)));
        y += 17;
    }
}

} // namespace snapid::cli
