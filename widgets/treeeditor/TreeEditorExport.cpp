// SPDX-License-Identifier: Apache-2.0
// The tree editor's exports: PNG or SVG of the drawn tree, Graphviz DOT of all trees.
#include "treeeditor/TreeEditorWidget.h"

#include "treeeditor/TreeCanvas.h"

#include "common/PhaseText.h"
#include "common/ViewExport.h"

#include "method/TreeDot.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QPainter>
#include <QSettings>

namespace snapid::widgets {

// ---- export ---------------------------------------------------------------------------------

bool TreeEditorWidget::exportDot(const QString& path, QString* error) {
    if (!_hasModel) {
        if (error) *error = tr("%1: no model to export").arg(path);
        return false;
    }
    const std::string dot = modelToDot(_model);
    QString reason;
    const bool written = writeFileAtomically(
        path, [&](QIODevice& file, QString&) { return file.write(dot.data(), qint64(dot.size())) == qint64(dot.size()); },
        &reason);
    if (!written && error) *error = QStringLiteral("%1: %2").arg(path, reason);
    return written;
}

bool TreeEditorWidget::exportImage(const QString& path, QString* error) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("dot") || suffix == QLatin1String("gv")) return exportDot(path, error);
    return exportPicture(
        path, _canvas->pictureSize(), [this](QPainter& p, const QSize&) { _canvas->paintPicture(p); },
        tr("SnapID %1 tree").arg(phaseLabelText(_phase)), error);
}

void TreeEditorWidget::_exportWithDialog() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    const QString last = settings.value(QStringLiteral("exportPath"), QStringLiteral("tree-%1.png").arg(phaseKeyText(_phase)))
                             .toString();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export tree"), last, tr("PNG image (*.png);;SVG drawing (*.svg);;Graphviz DOT, all trees (*.dot)"));
    if (path.isEmpty()) return;
    settings.setValue(QStringLiteral("exportPath"), path);
    QString error;
    _status->setText(exportImage(path, &error) ? tr("Exported %1").arg(path) : error);
}

} // namespace snapid::widgets
