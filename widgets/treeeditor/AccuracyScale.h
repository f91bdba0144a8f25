// SPDX-License-Identifier: Apache-2.0
// The colour scale of a node's LOO eq. (1) accuracy, shared by the tree drawing, its legend and
// the inspector, so that a colour means the same everywhere in the tree editor.
#pragma once

#include <QColor>
#include <QString>

#include <vector>

namespace snapid::widgets {

/// One band of the scale: accuracies above `lowerBound` (and at most the next band's bound).
struct AccuracyBand {
    double lowerBound = 0.0;
    QColor color;
    QString label; ///< translated, e.g. "85-95 %"
};

/// The bands from the best down. The 0.85 bound is the identifier's default accuracy threshold
/// (a node at or below it makes a path uncertain), so orange and red nodes are the ones that
/// send an insertion to probing.
std::vector<AccuracyBand> accuracyBands();

/// The colour of an eq. (1) accuracy in [0, 1].
QColor accuracyColor(double eq1);

} // namespace snapid::widgets
