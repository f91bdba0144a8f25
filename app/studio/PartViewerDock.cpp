// The 3-D part viewer's dock (widgets/partviewer when built).
#include "ViewDocks.h"

#include "CellSession.h"

#ifdef SNAPID_HAVE_PARTVIEWER
#include "partviewer/PartViewerWidget.h"
#endif

#include <QLabel>

namespace snapid::studio {

namespace {
class PartViewerDock final : public ViewDock {
public:
    PartViewerDock(const ViewContext& context, QWidget* parent) : ViewDock(QStringLiteral("partViewer"), parent) {
#ifdef SNAPID_HAVE_PARTVIEWER
        _viewer = new snapid::widgets::partviewer::PartViewerWidget(this);
        if (!context.urdfPath.isEmpty()) _viewer->loadRobot(context.urdfPath);
        setView(_viewer, true);
#else
        (void)context;
        setView(notBuiltLabel(tr("3-D part viewer"), this), false);
#endif
        retranslateUi();
    }
#ifdef SNAPID_HAVE_PARTVIEWER
    void showSnapshot(const CellSnapshot& snapshot) override {
        _viewer->setJointAngles(snapshot.jointAngles_rad);
        _viewer->setPartPose(snapshot.tcp);
        _viewer->setMeasuredWrench(snapshot.wrench);
        _viewer->setHookStates(snapshot.hookStates);
    }
    void liveTrialStarted() override { _viewer->clearMeasuredWrench(); }
    bool exportImage(const QString& path) override { return _viewer->exportImage(path); }
#endif
    void retranslateUi() override { setWindowTitle(tr("3-D view")); }

private:
#ifdef SNAPID_HAVE_PARTVIEWER
    snapid::widgets::partviewer::PartViewerWidget* _viewer = nullptr;
#endif
};
} // namespace

ViewDock* createPartViewerDock(const ViewContext& context, QWidget* parent) {
    return new PartViewerDock(context, parent);
}

} // namespace snapid::studio
