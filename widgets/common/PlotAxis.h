// SPDX-License-Identifier: Apache-2.0
// Axes shared by the QPainter plots (F/T plot, score scatter): nice tick values, the mapping from
// data to pixels and the drawing of a framed axis box with ticks, grid and labels.
#pragma once

#include <QMarginsF>
#include <QRectF>
#include <QString>

#include <optional>
#include <vector>

class QFontMetricsF;
class QPainter;

namespace snapid::widgets {

/// Tick values of an axis: multiples of 1, 2 or 5 x 10^k inside [lo, hi].
struct AxisTicks {
    std::vector<double> values;
    double step = 0.0;
    int decimals = 0; ///< digits after the point that show the step exactly
};

/// At most about `maxTicks` round tick values covering [lo, hi] (lo < hi; otherwise none).
AxisTicks niceTicks(double lo, double hi, int maxTicks = 6);

/// A tick value as text with `decimals` digits; "-0" is written "0".
QString formatTick(double value, int decimals);

/// [lo, hi] grown by `fraction` of its width on each side; an empty or degenerate range becomes
/// a unit-wide one around its value, so that a flat curve still gets an axis.
std::pair<double, double> paddedRange(double lo, double hi, double fraction = 0.05);

/// Linear map between a data rectangle [x0, x1] x [y0, y1] and a pixel rectangle (y up).
class PlotMapping {
public:
    PlotMapping() = default;
    PlotMapping(const QRectF& pixels, double x0, double x1, double y0, double y1);

    bool isValid() const { return _pixels.width() > 0 && _pixels.height() > 0 && _x1 > _x0 && _y1 > _y0; }
    const QRectF& pixels() const { return _pixels; }
    double xMin() const { return _x0; }
    double xMax() const { return _x1; }
    double yMin() const { return _y0; }
    double yMax() const { return _y1; }

    double toPixelX(double x) const { return _pixels.left() + (x - _x0) * _pixels.width() / (_x1 - _x0); }
    double toPixelY(double y) const { return _pixels.bottom() - (y - _y0) * _pixels.height() / (_y1 - _y0); }
    QPointF toPixel(double x, double y) const { return {toPixelX(x), toPixelY(y)}; }
    double toDataX(double px) const { return _x0 + (px - _pixels.left()) * (_x1 - _x0) / _pixels.width(); }
    double toDataY(double py) const { return _y0 + (_pixels.bottom() - py) * (_y1 - _y0) / _pixels.height(); }

private:
    QRectF _pixels;
    double _x0 = 0.0, _x1 = 1.0, _y0 = 0.0, _y1 = 1.0;
};

struct AxisStyle {
    QString xLabel;
    QString yLabel;
    bool xTickLabels = true; ///< false for the upper panels of a stack sharing one time axis
    bool grid = true;
    /// At most about so many ticks; fewer when their values would run together (a short strip).
    int maxXTicks = 8;
    int maxYTicks = 5;
    /// Ticks chosen by the caller (the score scatter fits them to its labels' widths) instead
    /// of niceTicks() with maxXTicks / maxYTicks.
    std::optional<AxisTicks> xTicks;
    std::optional<AxisTicks> yTicks;
};

/// A text drawAxes() writes and the rectangle it takes (the line's full height, ascent and
/// descent); `vertical`: the y title, read bottom to top.
struct AxisLabel {
    QRectF rect;
    QString text;
    bool vertical = false;
};

/// The tick values and axis titles drawAxes() writes for `mapping` and where: the painter draws
/// them from here, and the tests check that no two of them (or another panel's) touch.
std::vector<AxisLabel> axisLabels(const QFontMetricsF& metrics, const PlotMapping& mapping, const AxisStyle& style);

/// Space around a plot rectangle that drawAxes() needs for its tick labels and axis titles.
QMarginsF axisMargins(const QFontMetricsF& metrics, const AxisStyle& style);

/// Draws the grid, the frame, the ticks with their values and the axis titles of `mapping`.
/// The caller clips its curves to mapping.pixels() itself.
void drawAxes(QPainter& painter, const PlotMapping& mapping, const AxisStyle& style);

} // namespace snapid::widgets
