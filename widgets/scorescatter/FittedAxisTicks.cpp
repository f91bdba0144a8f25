// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/FittedAxisTicks.h"

#include <QFontMetricsF>

#include <cmath>

namespace snapid::widgets {

namespace {

/// The multiples of `step` in [lo, hi], with the digits that show the step.
AxisTicks ticksWithStep(double lo, double hi, double step) {
    AxisTicks ticks;
    ticks.step = step;
    ticks.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    const long long first = static_cast<long long>(std::ceil(lo / step - 1e-9));
    const long long last = static_cast<long long>(std::floor(hi / step + 1e-9));
    for (long long k = first; k <= last && ticks.values.size() < 1000; ++k) ticks.values.push_back(k == 0 ? 0.0 : k * step);
    return ticks;
}

/// The round step after `step`: 1 -> 2 -> 5 -> 10 (times a power of ten).
double nextStep(double step) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double factor = step / magnitude;
    return (factor < 1.5 ? 2.0 : factor < 3.5 ? 5.0 : 10.0) * magnitude;
}

double labelExtent(const QFontMetricsF& metrics, const AxisTicks& ticks, double value, bool horizontal) {
    return horizontal ? metrics.horizontalAdvance(formatTick(value, ticks.decimals)) : metrics.height();
}

bool labelsKeepGap(const AxisTicks& ticks, double pixelsPerUnit, const QFontMetricsF& metrics, bool horizontal,
                   double minGap_px) {
    for (std::size_t i = 1; i < ticks.values.size(); ++i) {
        const double distance = (ticks.values[i] - ticks.values[i - 1]) * pixelsPerUnit;
        const double halves = (labelExtent(metrics, ticks, ticks.values[i - 1], horizontal) +
                               labelExtent(metrics, ticks, ticks.values[i], horizontal)) / 2;
        if (distance < halves + minGap_px) return false;
    }
    return true;
}

} // namespace

double tickLabelGap(const QFontMetricsF& metrics) { return metrics.horizontalAdvance(QLatin1Char('0')); }

AxisTicks fittedTicks(double lo, double hi, double length_px, const QFontMetricsF& metrics, bool horizontal,
                      int maxTicks, double minGap_px) {
    AxisTicks ticks = niceTicks(lo, hi, maxTicks);
    if (ticks.values.size() < 2 || !(length_px > 0)) return ticks;
    const double pixelsPerUnit = length_px / (hi - lo);
    // Wider steps until the labels keep their gap; the step only grows, so this ends.
    while (!labelsKeepGap(ticks, pixelsPerUnit, metrics, horizontal, minGap_px)) {
        AxisTicks wider = ticksWithStep(lo, hi, nextStep(ticks.step));
        if (wider.values.size() < 2) {
            // Even two labels touch: one, in the middle, cannot run into another.
            const double middle = ticks.values[ticks.values.size() / 2];
            ticks.values = {middle};
            return ticks;
        }
        ticks = std::move(wider);
    }
    return ticks;
}

std::vector<QRectF> tickLabelRects(const PlotMapping& m, const AxisTicks& ticks, const QFontMetricsF& metrics,
                                   Qt::Orientation axis) {
    // The positions of drawAxes(): x labels centred under their tick 4 px below the box, y labels
    // right-aligned 6 px left of it with their middle on the tick.
    std::vector<QRectF> rects;
    const QRectF& r = m.pixels();
    for (double v : ticks.values) {
        const double w = metrics.horizontalAdvance(formatTick(v, ticks.decimals));
        if (axis == Qt::Horizontal)
            rects.emplace_back(m.toPixelX(v) - w / 2, r.bottom() + 4, w, metrics.height());
        else
            rects.emplace_back(r.left() - 6 - w, m.toPixelY(v) + metrics.ascent() / 2 - 1 - metrics.ascent(), w,
                               metrics.height());
    }
    return rects;
}

} // namespace snapid::widgets
