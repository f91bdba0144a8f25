// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionSummaryPage.h"

#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/OffsetPlaneWidget.h"

#include "workflows/WorkflowContext.h"

#include "common/StateColors.h"

#include <QAction>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <map>
#include <set>

namespace snapid::studio {

CollectionSummaryPage::CollectionSummaryPage(CollectionWizard& wizard) : _wizard(wizard) {
    setObjectName(QStringLiteral("collectionSummaryPage"));
    setTitle(tr("Summary"));
    setSubTitle(tr("What the campaign recorded and where on the dx–dθz plane."));
    setFinalPage(true);

    _counts = new QLabel;
    _counts->setObjectName(QStringLiteral("collectionCounts"));
    _counts->setTextFormat(Qt::RichText);
    _counts->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    _plane = new OffsetPlaneWidget;
    _plane->setObjectName(QStringLiteral("summaryPlane"));
    _makeActive = new QCheckBox(tr("Make it the project's active dataset"));
    _makeActive->setObjectName(QStringLiteral("collectionMakeActive"));
    _makeActive->setChecked(true);
    _train = new QPushButton(tr("Train…"));
    _train->setObjectName(QStringLiteral("collectionTrain"));

    auto* left = new QVBoxLayout;
    left->addWidget(_counts, 1);
    left->addWidget(_makeActive);
    left->addWidget(_train, 0, Qt::AlignLeft);
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addWidget(_plane, 2);
    connect(_train, &QPushButton::clicked, this, &CollectionSummaryPage::train);
}

void CollectionSummaryPage::initializePage() {
    const auto campaign = _wizard.campaign();
    if (!campaign) return;
    const auto status = campaign->status();
    std::map<int, int> perState; // 0: unlabelled
    std::vector<OffsetPlaneWidget::Point> points;
    std::set<std::string> recorded;
    for (const auto& t : campaign->recordedTrials()) {
        ++perState[t.state.value_or(0)];
        points.push_back({t.offset.dx_mm, t.offset.dtheta_z_deg, OffsetPlaneWidget::Point::Kind::Recorded, t.state});
        recorded.insert(t.id);
    }
    const auto skipped = campaign->skipped();
    for (const auto& t : campaign->plan().trials)
        if (!recorded.count(t.id))
            points.push_back({t.offset.dx_mm, t.offset.dtheta_z_deg,
                              skipped.count(t.id) ? OffsetPlaneWidget::Point::Kind::Skipped : OffsetPlaneWidget::Point::Kind::Planned, {}});
    _plane->setPoints(std::move(points));

    QString html = tr("<p><b>%1</b>: %2 recorded, %3 skipped, %4 not run, of %5 planned.</p>")
                       .arg(_wizard.datasetName().toHtmlEscaped())
                       .arg(status.committed)
                       .arg(status.skipped)
                       .arg(status.remaining())
                       .arg(status.total);
    html += QStringLiteral("<table cellspacing='4'>");
    for (const auto& [state, count] : perState) {
        const QString swatch = QStringLiteral("<span style='color:%1'>■</span>")
                                   .arg(snapid::widgets::stateColor(state ? std::optional<int>(state) : std::nullopt).name());
        const QString name = state == 0 ? tr("unlabelled") : state == 1 ? tr("state 1 (success)") : tr("state %1").arg(state);
        html += QStringLiteral("<tr><td>%1 %2</td><td align='right'>%3</td></tr>").arg(swatch, name).arg(count);
    }
    html += QStringLiteral("</table>");
    _counts->setText(html);

    QAction* retrain = _wizard.views().workflowAction(QStringLiteral("retrainDeployAction"));
    _train->setEnabled(retrain != nullptr && status.committed > 0);
    _train->setToolTip(retrain ? tr("Retrain & deploy on the project's dataset") : tr("The retrain workflow is not installed"));
}

QString CollectionSummaryPage::countsText() const { return _counts->text(); }

void CollectionSummaryPage::train() {
    QAction* retrain = _wizard.views().workflowAction(QStringLiteral("retrainDeployAction"));
    if (!retrain) return;
    if (_makeActive->isChecked()) _wizard.activateDataset();
    retrain->trigger();
}

} // namespace snapid::studio
