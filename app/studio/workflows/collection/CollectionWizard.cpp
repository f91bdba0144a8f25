// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionWizard.h"
#include "CoreMessageText.h"

#include "workflows/collection/CollectionCellCheckPage.h"
#include "workflows/collection/CollectionPlanPage.h"
#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionSummaryPage.h"
#include "workflows/collection/OperatorPartSupply.h"

#include "CellSession.h"

#include "cell/CampaignAppend.h"
#include "workflows/WorkflowContext.h"

#include <QCheckBox>
#include <QMessageBox>
#include <QPushButton>

#include <optional>
#include <utility>

Q_LOGGING_CATEGORY(lcCollection, "snapid.studio.collection")

namespace snapid::studio {

CollectionWizard::CollectionWizard(WorkflowContext& context, WorkflowViews& views, OperatorPartSupply& supply, QWidget* parent)
    : QWizard(parent), _context(context), _views(views), _supply(supply) {
    setObjectName(QStringLiteral("collectionWizard"));
    setWindowTitle(tr("Collect Data"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setOption(QWizard::HaveHelpButton, false);
    setPage(PlanPageId, new CollectionPlanPage(*this));
    setPage(CellCheckPageId, new CollectionCellCheckPage(*this));
    setPage(RunPageId, new CollectionRunPage(*this));
    setPage(SummaryPageId, new CollectionSummaryPage(*this));
    setStartId(PlanPageId);
    if (const snapid::project::Project* project = context.project()) _startPoseShift = taughtStartPoseShift(*project);
    resize(960, 620);
}

void CollectionWizard::resumeCampaign(std::shared_ptr<snapid::cell::GuidedCampaign> campaign, const QString& datasetName) {
    _campaign = std::move(campaign);
    _plan = _campaign->plan();
    _datasetName = datasetName;
    // The campaign goes on from the start pose it started with (nominal when none was recorded).
    const snapid::project::Project* project = _context.project();
    _startPoseShift = project ? campaignStartPoseShift(*project, datasetName.toStdString()).value_or(StartPoseShift{})
                              : StartPoseShift{};
    setStartId(RunPageId);
}

void CollectionWizard::setPlan(snapid::cell::CampaignPlan plan, const QString& datasetName) {
    _plan = std::move(plan);
    _datasetName = datasetName;
    _appended.reset();
    _campaign.reset();
}

void CollectionWizard::setAppendedPlan(snapid::cell::CampaignPlan more, snapid::cell::CampaignPlan joined, const QString& datasetName) {
    setPlan(std::move(joined), datasetName);
    _appended = std::move(more);
}

bool CollectionWizard::startCampaign(QString* error) {
    if (!_plan || !_context.project()) {
        if (error) *error = tr("no plan or no project");
        return false;
    }
    try {
        const auto folder = _context.project()->datasetFolder(_datasetName.toStdString());
        if (_appended) {
            // Written once: the campaign's plan is the joined one from now on (a resume runs it).
            _plan = snapid::cell::appendToCampaign(folder, *_appended);
            _appended.reset();
            qCInfo(lcCollection).noquote() << tr("Collection: campaign '%1' continued: %n trial(s) planned in all", nullptr,
                                                 static_cast<int>(_plan->trials.size()))
                                                  .arg(_datasetName);
        }
        _campaign = std::make_shared<snapid::cell::GuidedCampaign>(folder, *_plan);
    } catch (const std::exception& e) {
        if (error) *error = coreMessageText(e);
        return false;
    }
    // A resume (from the Plan page or on reopening) runs the trials from the same start pose.
    setCampaignStartPoseShift(*_context.project(), _datasetName.toStdString(), _startPoseShift);
    _context.saveProject();
    return true;
}

void CollectionWizard::setStartPoseShift(const StartPoseShift& shift) {
    _startPoseShift = shift;
    if (snapid::project::Project* project = _context.project()) {
        setTaughtStartPoseShift(*project, shift);
        _context.saveProject();
    }
}

void CollectionWizard::showRecordedTrials(snapid::Dataset dataset) {
    const snapid::project::Project* project = _context.project();
    if (!project || _datasetName.isEmpty()) return;
    const std::string name = _datasetName.toStdString();
    if (!_previousDataset && project->activeDataset() != name) _previousDataset = project->activeDataset();
    _context.showDataset(name, std::move(dataset));
}

void CollectionWizard::activateDataset() {
    snapid::project::Project* project = _context.project();
    if (!project || _datasetName.isEmpty() || !_campaign) return;
    const int committed = _campaign->status().committed;
    if (committed == 0) return;
    const bool shown = project->activeDataset() == _datasetName.toStdString() && _context.dataset()
                       && _context.dataset()->trials.size() == std::size_t(committed);
    _previousDataset.reset();
    if (shown) return; // every trial is in the window already: no reload (it reads the model too)
    if (project->activeDataset() != _datasetName.toStdString()) {
        project->setActiveDataset(_datasetName.toStdString());
        _context.saveProject();
    }
    _context.reloadDataset();
}

void CollectionWizard::restorePreviousDataset() {
    snapid::project::Project* project = _context.project();
    if (!project || !_previousDataset) return;
    project->setActiveDataset(*std::exchange(_previousDataset, std::nullopt));
    _context.saveProject();
    _context.reloadDataset();
}

void CollectionWizard::reject() {
    const auto status = _campaign ? std::optional(_campaign->status()) : std::nullopt;
    if (_stopConfirmed || !status || status->remaining() == 0 || !isVisible()) {
        QWizard::reject();
        return;
    }
    auto* box = new QMessageBox(QMessageBox::Question, tr("Stop collecting?"),
                                tr("The campaign '%1' has %2 of %3 trials recorded (%4 to run).")
                                    .arg(_datasetName)
                                    .arg(status->committed)
                                    .arg(status->total)
                                    .arg(status->remaining()),
                                QMessageBox::Yes | QMessageBox::No, this);
    box->setObjectName(QStringLiteral("stopCollectingQuestion"));
    box->setInformativeText(tr("Every recorded trial is kept. Cell ▸ Collect Data… offers to resume the campaign."));
    box->button(QMessageBox::Yes)->setText(tr("Stop and resume later"));
    box->button(QMessageBox::No)->setText(tr("Go on collecting"));
    box->setDefaultButton(QMessageBox::No);
    box->setEscapeButton(QMessageBox::No);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this, [this, box] {
        if (box->clickedButton() != box->button(QMessageBox::Yes)) return;
        const auto status = _campaign->status(); // a trial may have been recorded meanwhile
        qCInfo(lcCollection).noquote() << tr("Collection: campaign '%1' stopped by the user with %2 of %3 trials recorded; "
                                             "Cell ▸ Collect Data… offers to resume it.")
                                              .arg(_datasetName)
                                              .arg(status.committed)
                                              .arg(status.total);
        _stopConfirmed = true;
        reject();
    });
    box->open(); // window-modal, no nested event loop
}

void CollectionWizard::done(int result) {
    // Closing while a trial runs stops the cell: what is recorded stays, the campaign resumes later.
    auto* run = qobject_cast<CollectionRunPage*>(page(RunPageId));
    if (run && run->state() == CollectionRunPage::State::Running) {
        _context.cellSession().endJob();
        _supply.cancel();
    }
    if (result == QDialog::Accepted) {
        auto* makeActive = findChild<QCheckBox*>(QStringLiteral("collectionMakeActive"));
        if (makeActive && makeActive->isChecked())
            activateDataset();
        else
            restorePreviousDataset();
    }
    QWizard::done(result);
}

} // namespace snapid::studio
