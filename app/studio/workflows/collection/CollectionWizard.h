// SPDX-License-Identifier: Apache-2.0
// The guided offset-pattern collection (Cell ▸ Collect Data…): 1 Plan, 2 Cell check, 3 Run,
// 4 Summary, over a GuidedCampaign in one of the project's dataset folders. Non-modal: the
// window's views (3-D viewer, F/T plot) show the running trial beside it.
#pragma once

#include "cell/Campaign.h"
#include "cell/GuidedCampaign.h"

#include "workflows/collection/StartPoseShift.h"

#include <QLoggingCategory>
#include <QString>
#include <QWizard>

#include <memory>
#include <optional>

Q_DECLARE_LOGGING_CATEGORY(lcCollection)

namespace snapid::studio {

/// The QSettings group of the wizard's remembered choices.
inline constexpr const char* kCollectionSettingsGroup = "workflows/collection";

class OperatorPartSupply;
class WorkflowContext;
class WorkflowViews;

class CollectionWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { PlanPageId, CellCheckPageId, RunPageId, SummaryPageId };

    CollectionWizard(WorkflowContext& context, WorkflowViews& views, OperatorPartSupply& supply, QWidget* parent = nullptr);

    /// Continues `campaign` (stored in the project's dataset `datasetName`): the wizard starts at
    /// the Run page. Call before show().
    void resumeCampaign(std::shared_ptr<snapid::cell::GuidedCampaign> campaign, const QString& datasetName);

    WorkflowContext& context() const { return _context; }
    WorkflowViews& views() const { return _views; }
    OperatorPartSupply& partSupply() const { return _supply; }

    /// The Plan page's result: the plan and the dataset it goes to.
    void setPlan(snapid::cell::CampaignPlan plan, const QString& datasetName);
    /// The Plan page's result when it continues the campaign in `datasetName`: `more` is added
    /// to it (appendToCampaign, as `snapid collect --append`) when the campaign starts; `joined`
    /// is the campaign's plan with it, as the page checked it.
    void setAppendedPlan(snapid::cell::CampaignPlan more, snapid::cell::CampaignPlan joined, const QString& datasetName);
    /// True while the plan continues an existing campaign and is not yet written to it.
    bool appendsToCampaign() const { return _appended.has_value(); }
    const std::optional<snapid::cell::CampaignPlan>& plan() const { return _plan; }
    QString datasetName() const { return _datasetName; }

    /// The campaign on disk (made from the plan on entering the Run page); may be null before.
    std::shared_ptr<snapid::cell::GuidedCampaign> campaign() const { return _campaign; }
    /// Creates the campaign folder for the plan (or opens the same plan there; for an appended
    /// plan, first adds it to the stored campaign.json, atomically). False with the reason in `error`.
    bool startCampaign(QString* error);

    /// The start pose the trials start from: the project's taught pose for a new campaign, the
    /// campaign's own (as it started) for a resumed one.
    const StartPoseShift& startPoseShift() const { return _startPoseShift; }
    /// Teaches (or, nominal, resets) the start pose: kept as the project's taught pose (project.json)
    /// and, once the campaign starts, as the campaign's.
    void setStartPoseShift(const StartPoseShift& shift);

    /// Shows the campaign's trials recorded so far (read off the GUI thread) in the window: from
    /// its first trial the campaign's dataset is the project's active dataset, each trial listed in
    /// the trial browser as soon as it is written.
    void showRecordedTrials(snapid::Dataset dataset);
    /// Makes the campaign's dataset the project's active dataset (read again only when the window
    /// does not show all of its trials yet).
    void activateDataset();
    /// Finish with "Make it the project's active dataset" unticked: the dataset active before the
    /// campaign showed its trials is active again.
    void restorePreviousDataset();

signals:
    /// The window's Stop (Esc) was pressed: the cell stops, a running trial pauses the campaign.
    void stopPressed();

public slots:
    /// Cancel, Esc or closing the window: while the campaign has trials to run, asks first
    /// (window-modal, no nested loop); stopping is logged and Cell ▸ Collect Data… offers to resume.
    void reject() override;

protected:
    void done(int result) override;

private:
    WorkflowContext& _context;
    WorkflowViews& _views;
    OperatorPartSupply& _supply;
    std::optional<snapid::cell::CampaignPlan> _plan;
    std::optional<snapid::cell::CampaignPlan> _appended; ///< added to the stored campaign on start
    QString _datasetName;
    std::shared_ptr<snapid::cell::GuidedCampaign> _campaign;
    StartPoseShift _startPoseShift;
    std::optional<std::string> _previousDataset; ///< active before showRecordedTrials() replaced it
    bool _stopConfirmed = false;
};

} // namespace snapid::studio
