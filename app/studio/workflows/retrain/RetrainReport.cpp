// SPDX-License-Identifier: Apache-2.0
#include "workflows/retrain/RetrainReport.h"
#include "CoreMessageText.h"

#include "common/StateColors.h"
#include "common/StateText.h"

#include "method/State.h"

#include <QCoreApplication>

namespace snapid::studio {

namespace {

// Free functions have no tr() of their own: this gives them one context that lupdate sees too.
struct ReportText {
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::RetrainReport)
};

QString escaped(const std::string& text) {
    return QString::fromStdString(text).toHtmlEscaped();
}

QString confusionTable(const snapid::ConfusionMatrix& matrix, const QString& title) {
    int total = 0;
    for (const auto& row : matrix.counts)
        for (int n : row) total += n;
    QString html = QStringLiteral("<h3>%1</h3>").arg(title.toHtmlEscaped());
    if (total == 0) return html + QStringLiteral("<p>%1</p>").arg(ReportText::tr("No labelled trials."));
    html += QStringLiteral("<table border='1' cellspacing='0' cellpadding='3'><tr><th>%1</th>")
                .arg(ReportText::tr("true \\ identified"));
    for (int s = 1; s <= snapid::kStateCount; ++s)
        html += QStringLiteral("<th style='background:%1'>%2</th>")
                    .arg(snapid::widgets::stateColor(s).lighter(150).name())
                    .arg(s);
    html += QStringLiteral("</tr>");
    for (int t = 1; t <= snapid::kStateCount; ++t) {
        const auto& row = matrix.counts[static_cast<size_t>(t - 1)];
        int rowSum = 0;
        for (int n : row) rowSum += n;
        if (rowSum == 0) continue; // a state the validation data does not hold
        html += QStringLiteral("<tr><th style='background:%1'>%2</th>")
                    .arg(snapid::widgets::stateColor(t).lighter(150).name())
                    .arg(t);
        for (int p = 1; p <= snapid::kStateCount; ++p) {
            const int n = row[static_cast<size_t>(p - 1)];
            const QString style = n == 0 ? QString() : p == t ? QStringLiteral(" style='background:#c8efc8'")
                                                              : QStringLiteral(" style='background:#f6c9c9'");
            html += QStringLiteral("<td align='right'%1>%2</td>").arg(style, n ? QString::number(n) : QString());
        }
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

} // namespace

QString percentText(int numerator, int denominator) {
    if (denominator == 0) return ReportText::tr("n/a");
    return QStringLiteral("%1 %").arg(100.0 * numerator / denominator, 0, 'f', 1);
}

QString percentText(double rate) {
    return QStringLiteral("%1 %").arg(100.0 * rate, 0, 'f', 1);
}

QString modelSourceText(const std::string& source) {
    if (source == "trained") return ReportText::tr("trained");
    if (source == "edited") return ReportText::tr("edited");
    if (source == "imported") return ReportText::tr("imported");
    return QString::fromStdString(source); // another tool's word: shown as written
}

QString candidateReportHtml(const CandidateCheck& check, const ReportHeading& heading, const QStringList& diff,
                            bool hasDeployed) {
    const snapid::SuccessRates& r = check.report.rates;
    QString html = QStringLiteral("<h2>%1</h2>").arg(heading.title.toHtmlEscaped());
    html += QStringLiteral("<p>%1 <b>%2</b></p>").arg(ReportText::tr("Validated by"), coreMessageText(check.method).toHtmlEscaped());
    if (check.passed)
        html += QStringLiteral("<p style='color:#1a7f1a'><b>%1</b> (%2)</p>")
                    .arg(ReportText::tr("Passes the acceptance gate"), heading.gateSummary.toHtmlEscaped());
    else {
        html += QStringLiteral("<p style='color:#b01010'><b>%1</b> (%2)</p><ul>")
                    .arg(ReportText::tr("Fails the acceptance gate"), heading.gateSummary.toHtmlEscaped());
        for (const std::string& reason : check.reasons) html += QStringLiteral("<li>%1</li>").arg(coreMessageText(reason).toHtmlEscaped());
        html += QStringLiteral("</ul>");
    }

    html += QStringLiteral("<h3>%1</h3><table border='1' cellspacing='0' cellpadding='3'>").arg(ReportText::tr("Success rates (Tables 2-4)"));
    html += QStringLiteral("<tr><th></th><th>%1</th><th>%2</th></tr>").arg(ReportText::tr("correct"), ReportText::tr("rate"));
    const auto rateRow = [](const QString& name, int correct, int of) {
        return QStringLiteral("<tr><td>%1</td><td align='right'>%2 / %3</td><td align='right'>%4</td></tr>")
            .arg(name.toHtmlEscaped())
            .arg(correct)
            .arg(of)
            .arg(percentText(correct, of));
    };
    html += rateRow(ReportText::tr("Table 2: assembly only"), r.assemblyCorrect, r.trials);
    html += rateRow(ReportText::tr("Table 3: probing only"), r.probingOnlyCorrect, r.probingTrials);
    html += rateRow(ReportText::tr("Table 4: probing after an uncertain assembly"), r.combinedCorrect, r.trials);
    html += QStringLiteral("</table><p>%1</p>")
                .arg(ReportText::tr("Probed %1, improved %2, deteriorated %3.").arg(r.probed).arg(r.improved).arg(r.deteriorated));

    html += QStringLiteral("<h3>%1</h3>").arg(ReportText::tr("Tree nodes, eq. (1) accuracy (Table 1)"));
    if (check.nodeAccuracies.empty()) html += QStringLiteral("<p>%1</p>").arg(ReportText::tr("No internal nodes."));
    else {
        html += QStringLiteral("<table border='1' cellspacing='0' cellpadding='3'>");
        for (const auto& [node, accuracy] : check.nodeAccuracies)
            html += QStringLiteral("<tr><td>%1</td><td align='right'>%2</td></tr>").arg(escaped(node), percentText(accuracy));
        html += QStringLiteral("</table>");
    }

    html += confusionTable(check.report.assemblyConfusion, ReportText::tr("Confusion matrix: assembly only"));
    html += confusionTable(check.report.combinedConfusion, ReportText::tr("Confusion matrix: with probing"));

    html += QStringLiteral("<h3>%1</h3>").arg(ReportText::tr("Per state and offset (Table 5)"));
    if (check.report.perOffset.empty()) html += QStringLiteral("<p>%1</p>").arg(ReportText::tr("No labelled trials."));
    else {
        html += QStringLiteral("<table border='1' cellspacing='0' cellpadding='3'><tr><th>%1</th><th>%2</th>"
                               "<th>%3</th><th>%4</th><th>%5</th><th>%6</th></tr>")
                    .arg(ReportText::tr("state"), ReportText::tr("dx (mm)"), ReportText::tr("dθz (°)"), ReportText::tr("trials"), ReportText::tr("assembly"), ReportText::tr("with probing"));
        for (const snapid::OffsetRow& row : check.report.perOffset)
            html += QStringLiteral("<tr><td>%1</td><td align='right'>%2</td><td align='right'>%3</td><td align='right'>%4</td>"
                                   "<td align='right'>%5</td><td align='right'>%6</td></tr>")
                        .arg(snapid::widgets::stateLabelText(row.state).toHtmlEscaped())
                        .arg(row.offset ? QString::number(row.offset->dx_mm, 'f', 2) : QStringLiteral("-"))
                        .arg(row.offset ? QString::number(row.offset->dtheta_z_deg, 'f', 2) : QStringLiteral("-"))
                        .arg(row.trials)
                        .arg(percentText(row.assemblyCorrect, row.trials))
                        .arg(percentText(row.combinedCorrect, row.trials));
        html += QStringLiteral("</table>");
    }

    html += QStringLiteral("<h3>%1</h3>").arg(ReportText::tr("Changes against the deployed model"));
    if (!hasDeployed) html += QStringLiteral("<p>%1</p>").arg(ReportText::tr("No model is deployed yet."));
    else if (diff.isEmpty()) html += QStringLiteral("<p>%1</p>").arg(ReportText::tr("The trees are the same as the deployed model's."));
    else {
        html += QStringLiteral("<ul>");
        for (const QString& line : diff) html += QStringLiteral("<li>%1</li>").arg(line.toHtmlEscaped());
        html += QStringLiteral("</ul>");
    }
    return html;
}

} // namespace snapid::studio
