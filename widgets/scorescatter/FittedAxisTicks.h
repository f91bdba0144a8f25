// SPDX-License-Identifier: Apache-2.0
// Tick values chosen from the labels' sizes: the densest round ticks whose labels, as drawAxes()
// places them, keep a gap between neighbours on an axis of any length (niceTicks() alone counts
// ticks, so "-15", "-10" and "-5" ran together on a narrow scatter).
#pragma once

#include "common/PlotAxis.h"

#include <QRectF>

#include <vector>

class QFontMetricsF;

namespace snapid::widgets {

/// The densest ticks of [lo, hi] with steps of 1, 2 or 5 x 10^k and at most `maxTicks` values
/// whose labels (in `metrics`) do not come closer than `minGap_px` along an axis of `length_px`
/// pixels; `horizontal` measures the labels' widths, else their heights. When no step leaves
/// room, the ticks of the widest step with two labels (or one, when the axis is shorter).
AxisTicks fittedTicks(double lo, double hi, double length_px, const QFontMetricsF& metrics, bool horizontal,
                      int maxTicks, double minGap_px);

/// The gap fittedTicks() keeps between labels: about a digit's width.
double tickLabelGap(const QFontMetricsF& metrics);

/// Where drawAxes() draws the tick labels of `ticks` under (x) or left of (y) the box of
/// `mapping`, in the same pixels.
std::vector<QRectF> tickLabelRects(const PlotMapping& mapping, const AxisTicks& ticks, const QFontMetricsF& metrics,
                                   Qt::Orientation axis);

} // namespace snapid::widgets
