// SPDX-License-Identifier: Apache-2.0
#include "ftplot/MinMaxDecimator.h"

#include <algorithm>
#include <cmath>

namespace snapid::widgets {

MinMaxDecimator::MinMaxDecimator(double x0, double x1, int columns)
    : _x0(x0), _x1(x1 > x0 ? x1 : x0 + 1.0), _columnCount(std::max(1, columns)),
      _columnsPerUnit(_columnCount / (_x1 - _x0)) {}

void MinMaxDecimator::add(double x, double y) {
    const int column = static_cast<int>(std::floor((x - _x0) * _columnsPerUnit));
    if (_columns.empty() || _columns.back().column != column) {
        _columns.push_back({column, y, y, y, y, 1});
        return;
    }
    DecimatedColumn& c = _columns.back();
    c.last = y;
    c.min = std::min(c.min, y);
    c.max = std::max(c.max, y);
    ++c.count;
}

QPolygonF MinMaxDecimator::polyline(double pixelLeft, double pixelWidth,
                                    const std::function<double(double)>& toPixelY) const {
    QPolygonF line;
    line.reserve(static_cast<int>(_columns.size()) * 4);
    const double columnWidth = pixelWidth / _columnCount;
    for (const DecimatedColumn& c : _columns) {
        const double px = pixelLeft + (c.column + 0.5) * columnWidth;
        if (c.count == 1) {
            line << QPointF(px, toPixelY(c.first));
            continue;
        }
        // Two points per column: the extreme nearer the column's first value first, so the
        // stroke enters from the side the curve came from and covers [min, max].
        const bool minFirst = std::abs(c.first - c.min) < std::abs(c.first - c.max);
        line << QPointF(px, toPixelY(minFirst ? c.min : c.max)) << QPointF(px, toPixelY(minFirst ? c.max : c.min));
    }
    return line;
}

} // namespace snapid::widgets
