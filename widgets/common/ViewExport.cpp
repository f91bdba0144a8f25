// SPDX-License-Identifier: Apache-2.0
#include "common/ViewExport.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QImageWriter>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>

#include <optional>

namespace snapid::widgets {

namespace {
// The translation context of the export messages; lupdate reads it from the macro.
struct ViewExportText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::ViewExport)
};
// The raster format of `path`'s suffix, or nothing (and `error` says so) when Qt cannot write it.
std::optional<QByteArray> rasterFormatOf(const QString& path, QString* error) {
    const QByteArray format = QFileInfo(path).suffix().toLower().toLatin1();
    if (QImageWriter::supportedImageFormats().contains(format)) return format;
    if (error)
        *error = QStringLiteral("%1: %2").arg(
            path, ViewExportText::tr("unknown image format '%1' (use .png or .svg)").arg(QString::fromLatin1(format)));
    return std::nullopt;
}

// Fills `error` with "PATH: reason" and returns false.
bool failWith(const QString& path, const QString& reason, QString* error) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, reason);
    return false;
}

} // namespace

bool writeFileAtomically(const QString& path, const WriteFunction& write, QString* reason) {
    QSaveFile file(path);
    QString why;
    bool written = file.open(QIODevice::WriteOnly);
    if (!written) why = file.errorString();
    if (written && !write(file, why)) {
        written = false;
        if (why.isEmpty()) why = file.errorString();
        file.cancelWriting();
    }
    if (written && !file.commit()) {
        written = false;
        why = file.errorString();
    }
    if (!written && reason) *reason = why;
    return written;
}

bool exportImageFile(const QString& path, const QImage& image, const QString& title, QString* error) {
    const auto format = rasterFormatOf(path, error);
    if (!format) return false;
    QString reason;
    return writeFileAtomically(
        path,
        [&](QIODevice& device, QString& why) {
            QImageWriter writer(&device, *format);
            if (!title.isEmpty()) writer.setText(QStringLiteral("Title"), title);
            if (writer.write(image)) return true;
            why = writer.errorString();
            return false;
        },
        &reason) || failWith(path, reason, error);
}

bool exportPicture(const QString& path, const QSize& size, const PaintFunction& paint,
                   const QString& title, QString* error, double scale) {
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (size.isEmpty()) return fail(ViewExportText::tr("nothing to export (empty size)"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("svg")) {
        QString reason;
        return writeFileAtomically(
            path,
            [&](QIODevice& device, QString& why) {
                QSvgGenerator generator;
                generator.setOutputDevice(&device);
                generator.setSize(size);
                generator.setViewBox(QRect(QPoint(0, 0), size));
                generator.setTitle(title);
                generator.setDescription(QStringLiteral("SnapID Studio"));
                QPainter painter;
                if (!painter.begin(&generator)) {
                    why = ViewExportText::tr("cannot write the SVG file");
                    return false;
                }
                painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
                paint(painter, size);
                return painter.end();
            },
            &reason) || failWith(path, reason, error);
    }
    if (!rasterFormatOf(path, error)) return false;
    QImage image(size * scale, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(scale);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        paint(painter, size);
    }
    return exportImageFile(path, image, title, error);
}

} // namespace snapid::widgets
