// SPDX-License-Identifier: Apache-2.0
// The 3-D part viewer's dock (widgets/partviewer).
#include "ViewDocks.h"

#include "CellSession.h"

#include "partviewer/PartViewerWidget.h"

#include "common/TrialSelection.h"

#include <QCoreApplication>
#include <QDir>
#include <QHash>
#include <QLabel>
#include <QLoggingCategory>
#include <QPointer>

#include <optional>

namespace snapid::studio {

namespace {
// Says which URDF the view loads: an installed Studio must read its own share/snapid/resources.
Q_LOGGING_CATEGORY(lcPartViewerDock, "snapid.studio.partviewer")

class PartViewerDock final : public ViewDock {
    // tr() in this class's own context (the one lupdate gives it; without this, the base's tr()).
    Q_DECLARE_TR_FUNCTIONS(snapid::studio::PartViewerDock)

public:
    PartViewerDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("partViewer"), parent) {
        _viewer = new snapid::widgets::partviewer::PartViewerWidget(this);
        if (!context.urdfPath.isEmpty()) _viewer->loadRobot(context.urdfPath);
        qCInfo(lcPartViewerDock).noquote() << tr("3-D view: robot from %1").arg(QDir::toNativeSeparators(_viewer->robotPath()));
        _selection = context.selection;
        if (_selection)
            connect(_selection, &snapid::widgets::TrialSelection::currentChanged, this, [this] { showCurrentTrial(); });
        setView(_viewer);
        retranslateUi();
    }
    void setDocuments(const snapid::Dataset* dataset, const snapid::Model* model) override {
        // Copied: the dataset may be replaced while the selection still names one of its trials.
        _offsets.clear();
        if (dataset) appendTrials(*dataset, 0, model);
        else showCurrentTrial();
    }
    void appendTrials(const snapid::Dataset& dataset, std::size_t first, const snapid::Model*) override {
        for (std::size_t i = first; i < dataset.trials.size(); ++i)
            _offsets.insert(QString::fromStdString(dataset.trials[i].id), dataset.trials[i].offset);
        showCurrentTrial();
    }
    void showSnapshot(const CellSnapshot& snapshot) override {
        _viewer->setLiveTrialRunning(snapshot.busy);
        _viewer->setJointAngles(snapshot.jointAngles_rad);
        _viewer->setPartPose(snapshot.tcp);
        _viewer->setMeasuredWrench(snapshot.wrench);
        _viewer->setHookStates(snapshot.hookStates);
    }
    void liveTrialStarted() override {
        _viewer->setLiveTrialRunning(true);
        _viewer->clearMeasuredWrench();
    }
    bool exportImage(const QString& path) override { return _viewer->exportImage(path); }
    QImage renderImage() override { return _viewer->hasGl() ? _viewer->renderImage() : QImage(); }
    void retranslateUi() override { setWindowTitle(tr("3-D view")); }

private:
    /// The selection's current trial as the part's pose (the dataset's offsets: dx and dθz only).
    void showCurrentTrial() {
        const QString id = _selection ? _selection->current() : QString();
        const auto found = _offsets.constFind(id);
        if (id.isEmpty() || found == _offsets.constEnd()) {
            _viewer->showSelectedTrial({}, std::nullopt);
            return;
        }
        std::optional<snapid::cell::PoseOffset> offset;
        if (*found) offset = snapid::cell::PoseOffset{.dx_mm = (*found)->dx_mm, .dtheta_z_deg = (*found)->dtheta_z_deg};
        _viewer->showSelectedTrial(id, offset);
    }

    snapid::widgets::partviewer::PartViewerWidget* _viewer = nullptr;
    QPointer<snapid::widgets::TrialSelection> _selection;
    QHash<QString, std::optional<snapid::Offset>> _offsets;
};
} // namespace

ViewDock* createPartViewerDock(const ViewContext& context, QWidget* parent) {
    return new PartViewerDock(context, parent);
}

} // namespace snapid::studio
