// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionWorkflow.h"

#include "workflows/collection/CollectionRunPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/OperatorPartSupply.h"
#include "workflows/collection/WizardPlacement.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"

#include "cell/GuidedCampaign.h"

#include <QAction>
#include <QFutureWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>
#include <utility>

namespace snapid::studio {

namespace {

/// A campaign of the project with trials still to run, opened off the GUI thread.
struct UnfinishedCampaign {
    QString project;   ///< the project folder it was found in
    QString dataset;
    std::shared_ptr<snapid::cell::GuidedCampaign> campaign;
    int others = 0;    ///< more unfinished campaigns in the project
};

class CollectionWorkflow : public QObject {
    Q_OBJECT
public:
    CollectionWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views)
        : QObject(&context), _host(host), _context(context), _views(views),
          _supply(std::make_shared<OperatorPartSupply>()) {
        setObjectName(QStringLiteral("collectionWorkflow"));
        _action = new QAction(tr("Collect &Data…"), host.window());
        _action->setObjectName(QStringLiteral("collectDataAction"));
        _action->setStatusTip(tr("Run a guided offset-pattern data-collection campaign on the cell"));
        // An unfinished campaign (one stopped with Cancel too) is offered first, then a new one.
        connect(_action, &QAction::triggered, this, [this] {
            if (_wizard || !_context.project()) return openWizard(nullptr, {});
            _openNewUnlessResumed = true;
            lookForUnfinishedCampaign();
        });
        if (QMenu* cellMenu = host.cellMenu()) cellMenu->addAction(_action);

        // A real cell asks the operator for each new part (and, outside the wizard, whether it
        // seated). The session calls these on its worker; the supply outlives the session's copy.
        std::shared_ptr<OperatorPartSupply> supply = _supply;
        context.cellSession().setOperatorPartSupply([supply](std::uint64_t seed) { supply->askForNewPart(seed); },
                                                   [supply] { return supply->askPartSeated(); });
        _stopAction = host.stopAction();
        if (_stopAction) connect(_stopAction, &QAction::triggered, _supply.get(), &OperatorPartSupply::cancel);
        connect(_supply.get(), &OperatorPartSupply::questionAsked, this, &CollectionWorkflow::onQuestion);
        connect(_supply.get(), &OperatorPartSupply::questionClosed, this, [this] {
            if (_prompt) _prompt->close();
        });

        connect(&context, &WorkflowContext::projectChanged, this, &CollectionWorkflow::lookForUnfinishedCampaign);
        connect(&_scan, &QFutureWatcher<UnfinishedCampaign>::finished, this, &CollectionWorkflow::offerResume);
    }

    OperatorPartSupply* supply() const { return _supply.get(); }

private:
    void openWizard(std::shared_ptr<snapid::cell::GuidedCampaign> campaign, const QString& dataset) {
        if (_wizard) {
            _wizard->raise();
            _wizard->activateWindow();
            return;
        }
        _wizard = new CollectionWizard(_context, _views, *_supply, _host.window());
        _wizard->setAttribute(Qt::WA_DeleteOnClose);
        if (_stopAction) connect(_stopAction, &QAction::triggered, _wizard, &CollectionWizard::stopPressed);
        if (campaign) _wizard->resumeCampaign(std::move(campaign), dataset);
        // Beside the 3-D viewer and the F/T plot: the user watches each trial being collected.
        // Placed before it shows (no jump from where Qt would put it), then again once shown, by
        // its measured frame and the minimum size of its laid-out pages.
        int given = placeBesideLiveViews(*_wizard, _views, *_host.window());
        _wizard->show();
        given += placeBesideLiveViews(*_wizard, _views, *_host.window());
        if (given)
            connect(_wizard, &QObject::destroyed, this, [this, given] { _views.changeLiveViewsHeight(given); });
    }

    void lookForUnfinishedCampaign() {
        const snapid::project::Project* project = _context.project();
        if (!project || _scan.isRunning()) return;
        const QString folder = QString::fromStdString(project->folder().string());
        std::vector<std::pair<QString, std::filesystem::path>> datasets;
        for (const std::string& name : project->datasetNames())
            datasets.emplace_back(QString::fromStdString(name), project->datasetFolder(name));
        // Reading the campaigns' datasets can take a while: off the GUI thread.
        _scan.setFuture(QtConcurrent::run([folder, datasets] {
            UnfinishedCampaign found;
            found.project = folder;
            for (const auto& [name, path] : datasets) {
                if (!snapid::cell::GuidedCampaign::hasTrialsToRun(path)) continue;
                if (found.campaign) {
                    ++found.others;
                    continue;
                }
                try {
                    found.campaign = snapid::cell::GuidedCampaign::resume(path);
                    found.dataset = name;
                } catch (const std::exception&) {
                    // A folder that cannot be resumed is not offered (the user sees it in the browser).
                }
            }
            return found;
        }));
    }

    void offerResume() {
        UnfinishedCampaign found = _scan.result();
        const snapid::project::Project* project = _context.project();
        const bool openNew = std::exchange(_openNewUnlessResumed, false);
        if (!found.campaign || _wizard || !project || QString::fromStdString(project->folder().string()) != found.project) {
            if (openNew) openWizard(nullptr, {});
            return;
        }
        const auto status = found.campaign->status();
        auto* box = new QMessageBox(QMessageBox::Question, tr("Resume the campaign?"),
                                    tr("The campaign '%1' stopped with %2 of %3 trials recorded (%4 to run).")
                                        .arg(found.dataset)
                                        .arg(status.committed)
                                        .arg(status.total)
                                        .arg(status.remaining()),
                                    QMessageBox::Yes | QMessageBox::No, _host.window());
        box->setObjectName(QStringLiteral("resumeCampaignQuestion"));
        box->setInformativeText(found.others > 0 ? tr("Resume it now? (%n more unfinished campaign(s) in this project.)", nullptr, found.others)
                                                 : tr("Resume it now? Nothing recorded is lost either way."));
        box->setDefaultButton(QMessageBox::Yes);
        box->setAttribute(Qt::WA_DeleteOnClose);
        auto campaign = found.campaign;
        const QString dataset = found.dataset;
        connect(box, &QMessageBox::finished, this, [this, box, campaign, dataset, openNew](int) {
            if (box->clickedButton() == box->button(QMessageBox::Yes) || box->result() == QMessageBox::Yes)
                openWizard(campaign, dataset);
            else if (openNew)
                openWizard(nullptr, {});
        });
        box->open(); // window-modal, no nested event loop
    }

    void onQuestion(OperatorPartSupply::Question question, const QString& text) {
        // The wizard's Run page shows the question itself; otherwise a small non-modal box.
        if (_wizard && _wizard->isVisible() && _wizard->currentId() == CollectionWizard::RunPageId) return;
        if (_prompt) _prompt->close();
        auto* box = new QMessageBox(QMessageBox::Information, tr("Part supply"), text, QMessageBox::NoButton, _host.window());
        box->setObjectName(QStringLiteral("partSupplyPrompt"));
        box->setWindowModality(Qt::NonModal);
        box->setAttribute(Qt::WA_DeleteOnClose);
        if (question == OperatorPartSupply::Question::NewPart) {
            box->addButton(tr("Done"), QMessageBox::AcceptRole)->setObjectName(QStringLiteral("partSupplyYes"));
        } else {
            box->addButton(tr("Yes"), QMessageBox::YesRole)->setObjectName(QStringLiteral("partSupplyYes"));
            box->addButton(tr("No"), QMessageBox::NoRole)->setObjectName(QStringLiteral("partSupplyNo"));
        }
        std::weak_ptr<OperatorPartSupply> supply = _supply;
        connect(box, &QMessageBox::buttonClicked, this, [supply](QAbstractButton* button) {
            if (auto s = supply.lock()) s->answer(button->objectName() == QLatin1String("partSupplyYes"));
        });
        _prompt = box;
        box->show();
    }

    WorkflowHost& _host;
    WorkflowContext& _context;
    WorkflowViews& _views;
    QAction* _stopAction = nullptr; ///< the window's Stop: cancels the part supply and the wizard's campaign
    std::shared_ptr<OperatorPartSupply> _supply;
    QAction* _action = nullptr;
    QPointer<CollectionWizard> _wizard;
    QPointer<QMessageBox> _prompt;
    QFutureWatcher<UnfinishedCampaign> _scan;
    bool _openNewUnlessResumed = false; // Collect Data… asked: a new wizard when nothing is resumed
};

} // namespace

void installCollectionWorkflow(WorkflowHost& host, WorkflowContext& context, WorkflowViews& views) {
    new CollectionWorkflow(host, context, views);
}

OperatorPartSupply* collectionPartSupply(QObject& root) {
    auto* workflow = dynamic_cast<CollectionWorkflow*>(root.findChild<QObject*>(QStringLiteral("collectionWorkflow")));
    return workflow ? workflow->supply() : nullptr;
}

} // namespace snapid::studio

#include "CollectionWorkflow.moc"
