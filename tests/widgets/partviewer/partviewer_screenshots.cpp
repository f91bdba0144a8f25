// SPDX-License-Identifier: Apache-2.0
// Not a test: writes the part viewer's documentation screenshots (docs/images/studio-partviewer*.png).
//   xvfb-run -a -s "-screen 0 1600x1000x24" partviewer_screenshots OUTPUT_DIR
#include "partviewer/PartViewerWidget.h"

#include "cell/VirtualCellWorld.h"

#include <QApplication>
#include <QSettings>
#include <QSignalSpy>

#include <cstdio>

using namespace snapid::widgets::partviewer;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName("SnapID-screenshots"); // default toggles, not the user's
    QSettings().setValue("views/partviewer/msaaSamples", 4);      // smooth edges even on llvmpipe
    const QString out = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QStringLiteral(".");

    // A live-like state from the virtual cell: an offset trial pushed down into the fixture.
    snapid::cell::VirtualCellWorld world(snapid::cell::PartDescription::fourHookBox());
    world.resetPart(7);
    const snapid::cell::PoseOffset offset{1.5, 0.0, 0.0, 0.0, 3.0};
    snapid::cell::MoveOptions slow;
    world.moveToStartPose(offset, slow);
    world.moveRelative(Eigen::Vector3d(0.0, 0.0, 4.2), slow);

    PartViewerWidget viewer;
    viewer.resize(1000, 700);
    viewer.show();
    QSignalSpy loaded(&viewer, &PartViewerWidget::robotLoadFinished);
    if (!viewer.robotLoaded() && !loaded.wait(10000)) return 1;
    viewer.setJointAngles(world.jointAngles());
    viewer.setPartPose(world.tcpPose());
    viewer.setHookStates(world.hookStates());
    viewer.setMeasuredWrench(world.trueWrench());
    std::vector<snapid::cell::TaskPose> path;
    for (int i = 0; i <= 4; ++i) {
        auto p = world.tcpPose();
        p.position_mm.z() -= 2.5 * i;                      // back off ...
        p.position_mm.x() -= offset.dx_mm * i / 4.0;       // ... while correcting the offset
        path.push_back(p);
    }
    viewer.setRecoveryPath(path);

    viewer.viewIso();
    QApplication::processEvents();
    bool ok = viewer.exportImage(out + "/studio-partviewer.png");
    viewer.viewPartsCloseUp();
    QApplication::processEvents();
    ok = viewer.exportImage(out + "/studio-partviewer-closeup.png") && ok;
    std::printf("%s\n", ok ? "written" : "failed");
    return ok ? 0 : 1;
}
