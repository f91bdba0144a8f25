// SPDX-License-Identifier: Apache-2.0
// The viewer's text overlays (force label, hook legend) as images drawn with the raster engine,
// so the GL view only uploads them as textures when their text changes.
#pragma once

#include "cell/SnapFitContact.h"

#include <QColor>
#include <QFont>
#include <QImage>
#include <QPointF>
#include <QString>

namespace snapid::widgets::partviewer {

/// "|F| = 12.3 N" on a light box, premultiplied RGBA at `devicePixelRatio` (its logical size is
/// image.deviceIndependentSize()).
QImage forceLabelImage(const QString& text, const QFont& font, qreal devicePixelRatio);
/// Where the force label's image goes (logical pixels, top-left) for the arrow tip at `tip`.
QPointF forceLabelTopLeft(QPointF tip);
/// The colour swatch and name of every hook phase, top to bottom (HookPhase order).
QImage hookLegendImage(const QFont& font, qreal devicePixelRatio);
/// Where the legend's image goes (logical pixels, top-left): the view's bottom-left corner.
QPointF hookLegendTopLeft(QSizeF view, QSizeF legend);
/// The colour of a hook phase in the legend (the scene's hookPhaseColor, opaque).
QColor hookLegendColor(snapid::cell::HookPhase phase);
/// The force label's text colour (dark red, as the arrow).
QColor forceLabelTextColor();

} // namespace snapid::widgets::partviewer
