// SPDX-License-Identifier: Apache-2.0
// Export of a QPainter view as a PNG (QImage) or an SVG (QSvgGenerator), chosen by the file suffix;
// every export file is written atomically (QSaveFile), so an existing file is replaced whole or kept.
#pragma once

#include <QSize>
#include <QString>

#include <functional>

class QIODevice;
class QImage;
class QPainter;

namespace snapid::widgets {

/// Paints a whole view into a painter of the given size (the same code paints the screen).
using PaintFunction = std::function<void(QPainter& painter, const QSize& size)>;

/// Writes what `paint` draws at `size` to `path`: SVG for ".svg", otherwise a raster image in the
/// suffix's format (PNG for ".png"), drawn at `scale` times the size on white. Returns false and
/// fills `error` (naming the file) when the file cannot be written or the suffix is unknown.
bool exportPicture(const QString& path, const QSize& size, const PaintFunction& paint,
                   const QString& title = {}, QString* error = nullptr, double scale = 1.0);

/// Writes `image` to `path` in the suffix's raster format, atomically. False and `error` (naming
/// the file) when the format is unknown or the file cannot be written.
bool exportImageFile(const QString& path, const QImage& image, const QString& title = {}, QString* error = nullptr);

/// Writes what `write` puts on the device to `path` through a QSaveFile: readers of `path` see the
/// old file until the new one is complete, and a failed write leaves the old file as it was.
/// `write` returns false (and may say why) to abandon the file. False and `reason` (the cause,
/// without the path) on any failure.
using WriteFunction = std::function<bool(QIODevice& device, QString& why)>;
bool writeFileAtomically(const QString& path, const WriteFunction& write, QString* reason = nullptr);

} // namespace snapid::widgets
