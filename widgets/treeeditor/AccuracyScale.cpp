// SPDX-License-Identifier: Apache-2.0
#include "treeeditor/AccuracyScale.h"

#include <QCoreApplication>

namespace snapid::widgets {

namespace {
// The translation context of the band labels; lupdate reads it from the macro.
struct AccuracyScaleText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::AccuracyScale)
};
} // namespace

std::vector<AccuracyBand> accuracyBands() {
    return {
        {0.95, QColor(0x1a, 0x98, 0x50), AccuracyScaleText::tr("> 95 %")},
        {0.85, QColor(0x91, 0xcf, 0x60), AccuracyScaleText::tr("85-95 %")},
        {0.70, QColor(0xfc, 0x8d, 0x59), AccuracyScaleText::tr("70-85 % (probes)")},
        {-1.0, QColor(0xd7, 0x30, 0x27), AccuracyScaleText::tr("\u2264 70 % (probes)")},
    };
}

QColor accuracyColor(double eq1) {
    const auto bands = accuracyBands();
    for (const auto& band : bands)
        if (eq1 > band.lowerBound) return band.color;
    return bands.back().color;
}

} // namespace snapid::widgets
