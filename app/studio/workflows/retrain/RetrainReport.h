// SPDX-License-Identifier: Apache-2.0
// The retrain workflow's report of a candidate model as rich text: the gate's verdict, the
// paper's Tables 1-5 (node accuracies, success rates, per-offset rows), both confusion matrices
// and the changes against the deployed model.
#pragma once

#include "workflows/retrain/RegistryAdapter.h"

#include <QString>
#include <QStringList>

namespace snapid::studio {

struct ReportHeading {
    QString title;        ///< "Trained on 'train' (131 trials)"
    QString gateSummary;  ///< "minimum 80.0 %, no node below 60.0 %"
};

/// The report as HTML for a QTextBrowser. `diff`: the changed nodes against the deployed
/// model (empty list and `hasDeployed` false: no model deployed yet).
QString candidateReportHtml(const CandidateCheck& check, const ReportHeading& heading, const QStringList& diff,
                            bool hasDeployed);

/// "93.1 %" (or "n/a" for a zero denominator).
QString percentText(int numerator, int denominator);
QString percentText(double rate);

/// A registry entry's source ("trained", "edited", "imported") in the user's language.
QString modelSourceText(const std::string& source);

} // namespace snapid::studio
