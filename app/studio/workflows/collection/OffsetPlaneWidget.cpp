// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/OffsetPlaneWidget.h"

#include "common/StateColors.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace snapid::studio {

OffsetPlaneWidget::OffsetPlaneWidget(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("offsetPlane"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void OffsetPlaneWidget::setPoints(std::vector<Point> points) {
    _points = std::move(points);
    update();
}

void OffsetPlaneWidget::setCurrent(std::optional<Point> current) {
    _current = current;
    update();
}

QStringList OffsetPlaneWidget::legendTexts() const {
    return {tr("planned"), tr("recorded (colour: state)"), tr("skipped"), tr("running")};
}

std::vector<QRectF> OffsetPlaneWidget::legendLayout(double* height) const {
    const QFontMetricsF fm(font());
    const double r = 4.0, row = fm.height() + 4, left = 8;
    std::vector<QRectF> at;
    double x = left, y = 2 + row / 2;
    for (const QString& text : legendTexts()) {
        const double w = 2 * r + 4 + fm.horizontalAdvance(text);
        if (x > left && x + w > width() - 4) { // the next row
            x = left;
            y += row;
        }
        at.emplace_back(x, y - row / 2, w, row);
        x += w + 12;
    }
    if (height) *height = y + row / 2;
    return at;
}

void OffsetPlaneWidget::drawLegend(QPainter& p) const {
    const QFontMetricsF fm(font());
    const QStringList texts = legendTexts();
    const std::vector<QRectF> items = legendLayout();
    const double r = 4.0;
    for (int i = 0; i < texts.size(); ++i) {
        const QPointF at(items[i].x() + r, items[i].center().y());
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(palette().text().color(), 1.0));
        if (i == 1) p.setBrush(snapid::widgets::stateColor(1));
        if (i == 2) {
            p.setPen(QPen(QColor(200, 60, 60), 1.6));
            p.drawLine(at + QPointF(-r, -r), at + QPointF(r, r));
            p.drawLine(at + QPointF(-r, r), at + QPointF(r, -r));
        } else {
            if (i == 3) p.setPen(QPen(palette().highlight().color(), 2.0));
            p.drawEllipse(at, r, r);
        }
        p.setPen(palette().text().color());
        p.drawText(QPointF(items[i].x() + 2 * r + 4, at.y() + fm.ascent() / 2 - 1), texts[i]);
    }
}

QPointF OffsetPlaneWidget::Frame::toScreen(double dx, double dt) const {
    return QPointF(plot.left() + (dx + rangeX) / (2 * rangeX) * plot.width(),
                   plot.bottom() - (dt + rangeT) / (2 * rangeT) * plot.height());
}

OffsetPlaneWidget::Frame OffsetPlaneWidget::frame() const {
    // The paper's +-2 mm / +-2 deg at least, whole units, symmetric about 0.
    Frame f;
    for (const Point& q : _points) {
        f.rangeX = std::max(f.rangeX, std::abs(q.dx_mm));
        f.rangeT = std::max(f.rangeT, std::abs(q.dtheta_z_deg));
    }
    f.rangeX = std::ceil(f.rangeX * 1.15);
    f.rangeT = std::ceil(f.rangeT * 1.15);
    const QFontMetrics fm(font());
    f.left = fm.horizontalAdvance(QStringLiteral("-10")) + fm.height() + 8;
    const int bottom = 2 * fm.height() + 6;
    double legend = 0;
    (void)legendLayout(&legend);
    const int top = int(std::ceil(legend)) + 6; // under the legend's rows
    f.plot = QRectF(f.left, top, std::max(10, width() - f.left - 10), std::max(10, height() - bottom - top));
    return f;
}

void OffsetPlaneWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const Frame f = frame();
    drawLegend(p);
    drawAxes(p, f);
    drawMarkers(p, f);
}

void OffsetPlaneWidget::drawAxes(QPainter& p, const Frame& f) const {
    const QFontMetrics fm(font());
    const QRectF& plot = f.plot;
    p.setPen(QPen(palette().mid().color(), 0.5));
    for (int k = -static_cast<int>(f.rangeX); k <= static_cast<int>(f.rangeX); ++k) {
        const QPointF a = f.toScreen(k, -f.rangeT);
        p.drawLine(a, f.toScreen(k, f.rangeT));
        p.drawText(QRectF(a.x() - 20, plot.bottom() + 2, 40, fm.height()), Qt::AlignCenter, QString::number(k));
    }
    for (int k = -static_cast<int>(f.rangeT); k <= static_cast<int>(f.rangeT); ++k) {
        const QPointF a = f.toScreen(-f.rangeX, k);
        p.drawLine(a, f.toScreen(f.rangeX, k));
        p.drawText(QRectF(plot.left() - f.left + fm.height(), a.y() - fm.height() / 2.0, f.left - fm.height() - 4, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(k));
    }
    p.setPen(QPen(palette().text().color(), 1.0));
    p.drawRect(plot);
    p.drawText(QRectF(plot.left(), plot.bottom() + fm.height() + 2, plot.width(), fm.height()), Qt::AlignCenter,
               tr("dx (mm)"));
    p.save();
    p.translate(fm.height() / 2.0 + 2, plot.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot.height() / 2, -fm.height() / 2.0, plot.height(), fm.height()), Qt::AlignCenter,
               tr("dθz (°)"));
    p.restore();
}

void OffsetPlaneWidget::drawMarkers(QPainter& p, const Frame& f) const {
    struct Cell {
        int planned = 0, recorded = 0, skipped = 0;
        std::optional<int> state;
    };
    std::map<std::pair<long, long>, Cell> cells;
    auto key = [](double dx, double dt) { return std::make_pair(std::lround(dx * 1000), std::lround(dt * 1000)); };
    for (const Point& q : _points) {
        Cell& c = cells[key(q.dx_mm, q.dtheta_z_deg)];
        if (q.kind == Point::Kind::Planned) ++c.planned;
        else if (q.kind == Point::Kind::Skipped) ++c.skipped;
        else {
            ++c.recorded;
            c.state = q.state;
        }
    }
    const double r = std::clamp(std::min(f.plot.width() / (8.0 * f.rangeX), f.plot.height() / (8.0 * f.rangeT)), 3.0, 9.0);
    for (const auto& [k, c] : cells) {
        const QPointF at = f.toScreen(k.first / 1000.0, k.second / 1000.0);
        if (c.recorded > 0) {
            p.setPen(QPen(palette().text().color(), 0.8));
            p.setBrush(snapid::widgets::stateColor(c.state));
            p.drawEllipse(at, r, r);
            if (c.recorded > 1 && r >= 6) {
                p.setPen(Qt::white);
                p.drawText(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r), Qt::AlignCenter, QString::number(c.recorded));
            }
        } else if (c.planned > 0) {
            p.setPen(QPen(palette().text().color(), c.planned > 1 ? 2.0 : 1.0));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(at, r, r);
        }
        if (c.skipped > 0 && c.recorded == 0) {
            p.setPen(QPen(QColor(200, 60, 60), 1.6));
            p.drawLine(at + QPointF(-r, -r), at + QPointF(r, r));
            p.drawLine(at + QPointF(-r, r), at + QPointF(r, -r));
        }
    }
    if (_current) {
        const QPointF at = f.toScreen(_current->dx_mm, _current->dtheta_z_deg);
        p.setPen(QPen(palette().highlight().color(), 2.5));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at, r + 4, r + 4);
    }
}

} // namespace snapid::studio
