// Export of a QPainter view as a PNG (QImage) or an SVG (QSvgGenerator), chosen by the file suffix.
#pragma once

#include <QSize>
#include <QString>

#include <functional>

class QPainter;

namespace snapid::widgets {

/// Paints a whole view into a painter of the given size (the same code paints the screen).
using PaintFunction = std::function<void(QPainter& painter, const QSize& size)>;

/// Writes what `paint` draws at `size` to `path`: SVG for ".svg", otherwise a raster image in the
/// suffix's format (PNG for ".png"), drawn at `scale` times the size on white. Returns false and
/// fills `error` (naming the file) when the file cannot be written or the suffix is unknown.
bool exportPicture(const QString& path, const QSize& size, const PaintFunction& paint,
                   const QString& title = {}, QString* error = nullptr, double scale = 1.0);

} // namespace snapid::widgets
