// SPDX-License-Identifier: Apache-2.0
// The F/T plot's exports: PNG/SVG pictures and the visible data as CSV.
#include "ftplot/FtPlotWidget.h"

#include "common/ChannelText.h"
#include "common/ViewExport.h"

#include "method/Channel.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QTextStream>

namespace snapid::widgets {

bool FtPlotWidget::exportImage(const QString& path) {
    return exportPicture(path, size(), [this](QPainter& p, const QSize& s) { render(p, s); }, tr("SnapID F/T plot"));
}

bool FtPlotWidget::exportCsv(const QString& path, QString* error) const {
    QString reason;
    if (writeFileAtomically(path, [this](QIODevice& file, QString&) { return writeCsv(file); }, &reason)) return true;
    if (error) *error = tr("%1: cannot write: %2").arg(path, reason);
    return false;
}

bool FtPlotWidget::writeCsv(QIODevice& file) const {
    QTextStream out(&file);
    QVector<int> channels;
    for (int c = 0; c < kChannelCount; ++c)
        if (_visible[static_cast<size_t>(c)]) channels.push_back(c);
    const auto [t0, t1] = visibleTimeRange();
    const auto number = [](double v) { return QString::number(v, 'g', 9); };
    if (_mode == Mode::Overlay) out << "trial,state,";
    out << "t [s]";
    for (int c : channels) out << ',' << channelLabelText(c) << " [" << channelUnitText(c) << ']';
    out << '\n';
    if (_mode == Mode::Live) {
        for (size_t i = _buffer.lowerBound(t0); i < _buffer.size() && _buffer.at(i).t_s <= t1; ++i) {
            out << number(_buffer.at(i).t_s);
            for (int c : channels) out << ',' << number(_buffer.at(i).wrench[static_cast<size_t>(c)]);
            out << '\n';
        }
    } else {
        for (const QString& id : _overlayIds) {
            const TrialCurves* it = overlayTrial(id);
            if (!it) continue;
            const Profile& prof = it->phases.at(_overlayPhase);
            const QString state = it->state ? QString::number(*it->state) : QString();
            for (size_t i = 0; i < prof.size(); ++i) {
                if (prof.t[i] < t0 || prof.t[i] > t1) continue;
                out << id << ',' << state << ',' << number(prof.t[i]);
                for (int c : channels) out << ',' << number(prof.channels[static_cast<size_t>(c)][i]);
                out << '\n';
            }
        }
    }
    out.flush();
    return out.status() == QTextStream::Ok;
}

void FtPlotWidget::exportWithDialog(const QString& suffix) {
    const QString filter = suffix == QLatin1String("csv") ? tr("CSV files (*.csv)")
                           : suffix == QLatin1String("svg") ? tr("SVG images (*.svg)")
                                                            : tr("PNG images (*.png)");
    QString path = QFileDialog::getSaveFileName(this, tr("Export the F/T plot"), QStringLiteral("ftplot.") + suffix, filter);
    if (path.isEmpty()) return;
    if (!path.endsWith(QLatin1Char('.') + suffix, Qt::CaseInsensitive)) path += QLatin1Char('.') + suffix;
    QString error;
    const bool ok = suffix == QLatin1String("csv") ? exportCsv(path, &error) : exportImage(path);
    if (!ok) QMessageBox::warning(this, tr("Export failed"), error.isEmpty() ? tr("%1: cannot write the file").arg(path) : error);
}

} // namespace snapid::widgets
