// SPDX-License-Identifier: Apache-2.0
// The retrain report's section on the self-calibration: the identification rule chosen on
// out-of-fold decisions and each tree's reliability plot (predicted probability against the
// observed frequency of being right, before and after calibration).
#pragma once

#include "method/Model.h"

#include <QImage>
#include <QString>

namespace snapid::studio {

/// The reliability diagram of the model's calibrated trees (out-of-fold bins, calibrated as
/// solid lines, raw as dashed); a null image when no tree is calibrated.
QImage reliabilityPlot(const snapid::Model& model, const QSize& size = {560, 300});

/// HTML: the chosen rule with its out-of-fold counts, Brier scores and the plot (inline PNG).
QString calibrationReportHtml(const snapid::Model& model);

} // namespace snapid::studio
