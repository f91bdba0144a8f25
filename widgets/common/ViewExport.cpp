#include "common/ViewExport.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QImageWriter>
#include <QPainter>
#include <QSvgGenerator>

namespace snapid::widgets {

namespace {
// The translation context of the export messages; lupdate reads it from the macro.
struct ViewExportText {
    Q_DECLARE_TR_FUNCTIONS(snapid::widgets::ViewExport)
};
} // namespace

bool exportPicture(const QString& path, const QSize& size, const PaintFunction& paint,
                   const QString& title, QString* error, double scale) {
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    if (size.isEmpty()) return fail(ViewExportText::tr("nothing to export (empty size)"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator generator;
        generator.setFileName(path);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(title);
        generator.setDescription(QStringLiteral("SnapID Studio"));
        QPainter painter;
        if (!painter.begin(&generator)) return fail(ViewExportText::tr("cannot write the SVG file"));
        painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
        paint(painter, size);
        painter.end();
        if (!QFileInfo::exists(path)) return fail(ViewExportText::tr("cannot write the SVG file"));
        return true;
    }
    if (!QImageWriter::supportedImageFormats().contains(suffix.toLatin1()))
        return fail(ViewExportText::tr("unknown image format '%1' (use .png or .svg)").arg(suffix));
    QImage image(size * scale, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(scale);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        paint(painter, size);
    }
    QImageWriter writer(path, suffix.toLatin1());
    if (!title.isEmpty()) writer.setText(QStringLiteral("Title"), title);
    if (!writer.write(image)) return fail(writer.errorString());
    return true;
}

} // namespace snapid::widgets
