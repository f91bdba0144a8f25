// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/CalibrationReport.h"
#include "CoreMessageText.h"

#include "workflows/retrain/RetrainReport.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>

namespace snapid::studio {

namespace {

struct CalibrationText {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::CalibrationReport)
};

QColor phaseColor(snapid::Phase phase) {
    switch (phase) {
    case snapid::Phase::Assembly: return QColor(0x1f, 0x77, 0xb4);
    case snapid::Phase::ProbePx: return QColor(0xd6, 0x27, 0x28);
    case snapid::Phase::ProbeNx: return QColor(0x2c, 0xa0, 0x2c);
    }
    return Qt::black;
}

void drawCurve(QPainter& p, const QRectF& area, const snapid::Reliability& r, const QColor& color, Qt::PenStyle style) {
    QPainterPath curve;
    bool first = true;
    for (const auto& b : r.bins) {
        if (b.count == 0) continue;
        const QPointF point(area.left() + b.meanPredicted * area.width(), area.bottom() - b.observed * area.height());
        if (first) curve.moveTo(point);
        else curve.lineTo(point);
        first = false;
        if (style == Qt::SolidLine) { // the calibrated bins as dots
            p.setPen(Qt::NoPen);
            p.setBrush(color);
            p.drawEllipse(point, 3.0, 3.0);
        }
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(color, 1.6, style));
    p.drawPath(curve);
}

} // namespace

QImage reliabilityPlot(const snapid::Model& model, const QSize& size) {
    bool any = false;
    for (const auto& pm : model.phases) any = any || pm.calibration.has_value();
    if (!any) return {};
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF area(48, 14, size.width() - 230, size.height() - 52); // the legend on the right
    p.setPen(QPen(Qt::gray, 1));
    p.drawRect(area);
    p.setPen(QPen(Qt::lightGray, 1, Qt::DotLine));
    p.drawLine(area.bottomLeft(), area.topRight()); // perfectly calibrated
    p.setPen(Qt::black);
    for (int k = 0; k <= 4; ++k) {
        const double v = k / 4.0;
        p.drawText(QPointF(area.left() + v * area.width() - 10, area.bottom() + 16), QString::number(v, 'f', 2));
        p.drawText(QPointF(area.left() - 34, area.bottom() - v * area.height() + 4), QString::number(v, 'f', 2));
    }
    p.drawText(QRectF(area.left(), area.bottom() + 20, area.width(), 16), Qt::AlignCenter,
               CalibrationText::tr("predicted probability of the decided state"));
    p.save();
    p.translate(12, area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-area.height() / 2, -10, area.height(), 16), Qt::AlignCenter, CalibrationText::tr("observed right"));
    p.restore();
    double legendY = area.top() + 10;
    for (const auto& pm : model.phases) {
        if (!pm.calibration) continue;
        const QColor color = phaseColor(pm.phase);
        drawCurve(p, area, pm.calibration->before, color.lighter(130), Qt::DashLine);
        drawCurve(p, area, pm.calibration->after, color, Qt::SolidLine);
        p.setPen(QPen(color, 2));
        p.drawLine(QPointF(area.right() + 10, legendY), QPointF(area.right() + 28, legendY));
        p.setPen(Qt::black);
        p.drawText(QPointF(area.right() + 32, legendY + 4), QString::fromUtf8(snapid::phaseKey(pm.phase).data()));
        p.drawText(QPointF(area.right() + 32, legendY + 18),
                   CalibrationText::tr("Brier %1 → %2").arg(pm.calibration->before.brier, 0, 'f', 3).arg(pm.calibration->after.brier, 0, 'f', 3));
        legendY += 40;
    }
    p.setPen(Qt::gray);
    p.drawText(QPointF(area.right() + 10, legendY + 4), CalibrationText::tr("dashed: raw"));
    return image;
}

namespace {

QString settingText(int p, double C, double gamma) {
    return CalibrationText::tr("p %1, C %2, gamma %3").arg(p).arg(C).arg(gamma);
}

// One line per tree: the searched settings, the nested held-out estimate, the walk, and its warnings.
QString searchHtml(const snapid::Model& model) {
    QString rows;
    for (const snapid::PhaseModel& pm : model.phases) {
        QStringList parts;
        if (pm.search) {
            const snapid::PhaseSearch& s = *pm.search;
            if (s.treeSetting) {
                parts << CalibrationText::tr("per tree: %1").arg(settingText(s.treeSetting->components, s.treeSetting->C, s.treeSetting->gamma));
            } else {
                QStringList nodes;
                for (const snapid::TreeNode& n : pm.tree.nodes)
                    if (!n.isLeaf())
                        nodes << CalibrationText::tr("node %1: %2").arg(n.id).arg(settingText(pm.fpcaOf(n).componentCount(), n.classifier.svm.C, n.classifier.svm.gamma));
                parts << CalibrationText::tr("per node: %1").arg(nodes.join(QStringLiteral("; ")));
            }
            parts << (s.foldSuccess.empty()
                          ? CalibrationText::tr("no held-out estimate (no outer fold could be trained)")
                          : CalibrationText::tr("held-out success %1 ± %2 over %3 nested folds")
                                .arg(percentText(s.success))
                                .arg(100 * s.spread, 0, 'f', 1)
                                .arg(s.foldSuccess.size()));
            // As `snapid train` / `inspect` print it: the paper's walk by sign goes unsaid.
            if (s.walk == snapid::NodeWalk::Probability)
                parts << CalibrationText::tr("walk: by probability (each node's side of P = 0.5)");
            if (s.walk == snapid::NodeWalk::SignElseProbability)
                parts << CalibrationText::tr("walk: by sign where a node's held-out decisions separate it, else by probability");
        }
        for (const std::string& w : pm.trainingWarnings)
            parts << CalibrationText::tr("warning: %1").arg(coreMessageText(w));
        if (parts.isEmpty()) continue;
        rows += QStringLiteral("<li><b>%1</b>: %2</li>")
                    .arg(QString::fromUtf8(snapid::phaseKey(pm.phase).data(), qsizetype(snapid::phaseKey(pm.phase).size())), parts.join(QStringLiteral("; ")).toHtmlEscaped());
    }
    if (rows.isEmpty()) return {};
    return QStringLiteral("<p>%1</p><ul>%2</ul>").arg(CalibrationText::tr("Search (nested cross-validation inside the training set):"), rows);
}

} // namespace

QString calibrationReportHtml(const snapid::Model& model) {
    QString html = QStringLiteral("<h3>%1</h3>").arg(CalibrationText::tr("Self-calibration (out-of-fold, inside the training set)"));
    html += searchHtml(model);
    const snapid::PhaseModel* assembly = model.phase(snapid::Phase::Assembly);
    if (!assembly || !assembly->identification)
        return html + QStringLiteral("<p>%1</p>").arg(CalibrationText::tr("Not self-calibrated: the paper's fixed rule applies."));
    const snapid::IdentificationChoice& c = *assembly->identification;
    if (!c.applies()) return html + QStringLiteral("<p>%1</p>").arg(coreMessageText(c.note).toHtmlEscaped());
    html += QStringLiteral("<p>%1 <b>%2</b></p>")
                .arg(CalibrationText::tr("Chosen rule:"), coreMessageText(snapid::identifySettingsText(c.settings)).toHtmlEscaped());
    html += QStringLiteral("<p>%1</p>")
                .arg(CalibrationText::tr("Out of fold (%1 folds): assembly only %2, final %3 (probed %4, improved %5, deteriorated %6); "
                                         "the paper's rule: final %7.")
                         .arg(c.folds)
                         .arg(percentText(c.chosen.assemblyCorrect, c.chosen.trials), percentText(c.chosen.finalCorrect, c.chosen.trials))
                         .arg(c.chosen.probed)
                         .arg(c.chosen.improved)
                         .arg(c.chosen.deteriorated)
                         .arg(percentText(c.paper.finalCorrect, c.paper.trials)));
    const QImage plot = reliabilityPlot(model);
    if (plot.isNull()) return html;
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    plot.save(&buffer, "PNG");
    html += QStringLiteral("<p><img src='data:image/png;base64,%1' width='%2' height='%3'/></p>")
                .arg(QString::fromLatin1(png.toBase64()))
                .arg(plot.width())
                .arg(plot.height());
    return html;
}

} // namespace snapid::studio
