// SPDX-License-Identifier: Apache-2.0
// Reduces a long curve to what one pixel column can show: its first, last, min and max value.
#pragma once

#include <QPolygonF>

#include <functional>
#include <vector>

namespace snapid::widgets {

/// One pixel column's summary of the points that fall in it (x ascending).
struct DecimatedColumn {
    int column = 0;
    double first = 0.0, last = 0.0, min = 0.0, max = 0.0;
    int count = 0;
};

/// Bins points of ascending x into `columns` equal columns over [x0, x1]; points outside the
/// range go to columns before 0 or from `columns` on, so the curve still leaves the plot's edges
/// in the right direction. The polyline through each column's min and max draws the pixels the
/// full curve would (PlotJuggler and oscilloscopes do the same).
class MinMaxDecimator {
public:
    MinMaxDecimator(double x0, double x1, int columns);

    void add(double x, double y);
    const std::vector<DecimatedColumn>& columns() const { return _columns; }
    /// The polyline in pixels: column c sits at pixelLeft + (c + 0.5) * width / columns.
    QPolygonF polyline(double pixelLeft, double pixelWidth, const std::function<double(double)>& toPixelY) const;

private:
    double _x0, _x1;
    int _columnCount;
    double _columnsPerUnit;
    std::vector<DecimatedColumn> _columns;
};

} // namespace snapid::widgets
