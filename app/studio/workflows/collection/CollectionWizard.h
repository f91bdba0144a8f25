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

class MainWindow;
class OperatorPartSupply;

class CollectionWizard : public QWizard {
    Q_OBJECT
public:
    enum PageId { PlanPageId, CellCheckPageId, RunPageId, SummaryPageId };

    CollectionWizard(MainWindow& window, OperatorPartSupply& supply, QWidget* parent = nullptr);

    /// Continues `campaign` (stored in the project's dataset `datasetName`): the wizard starts at
    /// the Run page. Call before show().
    void resumeCampaign(std::shared_ptr<snapid::cell::GuidedCampaign> campaign, const QString& datasetName);

    MainWindow& mainWindow() const { return _window; }
    OperatorPartSupply& partSupply() const { return _supply; }

    /// The Plan page's result: the plan and the dataset it goes to.
    void setPlan(snapid::cell::CampaignPlan plan, const QString& datasetName);
    const std::optional<snapid::cell::CampaignPlan>& plan() const { return _plan; }
    QString datasetName() const { return _datasetName; }

    /// The campaign on disk (made from the plan on entering the Run page); may be null before.
    std::shared_ptr<snapid::cell::GuidedCampaign> campaign() const { return _campaign; }
    /// Creates the campaign folder for the plan (or opens the same plan there). False with the
    /// reason in `error`.
    bool startCampaign(QString* error);

    /// The start pose the trials start from: the project's taught pose for a new campaign, the
    /// campaign's own (as it started) for a resumed one.
    const StartPoseShift& startPoseShift() const { return _startPoseShift; }
    /// Teaches (or, nominal, resets) the start pose: kept as the project's taught pose (project.json)
    /// and, once the campaign starts, as the campaign's.
    void setStartPoseShift(const StartPoseShift& shift);

    /// Makes the campaign's dataset the project's active dataset and reloads it in the window.
    void activateDataset();

public slots:
    /// Cancel, Esc or closing the window: while the campaign has trials to run, asks first
    /// (window-modal, no nested loop); stopping is logged and Cell ▸ Collect Data… offers to resume.
    void reject() override;

protected:
    void done(int result) override;

private:
    MainWindow& _window;
    OperatorPartSupply& _supply;
    std::optional<snapid::cell::CampaignPlan> _plan;
    QString _datasetName;
    std::shared_ptr<snapid::cell::GuidedCampaign> _campaign;
    StartPoseShift _startPoseShift;
    bool _stopConfirmed = false;
};

} // namespace snapid::studio
