// SPDX-License-Identifier: Apache-2.0
// A small raster plot (axes, ticks, curves, points, shaded cells, legend) drawn with QPainter
// into a PNG: the figures of the docs and `snapid plot`.
#pragma once

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QString>

#include <vector>

namespace snapid::cli {

/// The colour of a state 1..9 (snapid::stateRgb: the Studio's colours too), shared by every figure.
QColor stateColor(int state);

class PngPlot {
public:
    /// One panel of `size` pixels inside `canvas` at `origin`.
    PngPlot(QImage& canvas, QRectF area, QString title, QString xLabel, QString yLabel);

    void setRange(double x0, double x1, double y0, double y1);
    /// Range covering the data with a 5 % margin.
    void fitRange(const std::vector<double>& xs, const std::vector<double>& ys);
    void drawAxes();
    void drawCurve(const std::vector<double>& xs, const std::vector<double>& ys, QColor color, double width = 1.0);
    void drawPoint(double x, double y, QColor color, double radius = 3.0, bool ring = false);
    /// Shade grids (rows = y, cols = x) over the current range: where `side` is positive in `pos`,
    /// else in `neg`, stronger where |margin| <= 1, and draw the cells of side's zero contour darker.
    void drawRegions(const std::vector<std::vector<double>>& side, const std::vector<std::vector<double>>& margin,
                     QColor pos, QColor neg);
    void drawVerticalMarker(double x, QColor color, const QString& label);

private:
    QPointF map(double x, double y) const;
    QImage& _canvas;
    QRectF _area;
    QRectF _plot;
    QString _title, _xLabel, _yLabel;
    double _x0 = 0, _x1 = 1, _y0 = 0, _y1 = 1;
};

/// Draws a legend of states at the top right of `canvas`.
void drawStateLegend(QImage& canvas, const std::vector<int>& states, QPointF topLeft);

} // namespace snapid::cli
