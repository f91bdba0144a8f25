// SPDX-License-Identifier: Apache-2.0
// The part viewer as a user sees it: the shipped UR3 and parts rendered where they should be (pixel
// checks on the GL framebuffer), joints moving the robot, the close-up, a missing mesh reported, and
// the message instead of a crash where there is no OpenGL (also run on the offscreen platform).
#include "partviewer/OverlayLabels.h"
#include "partviewer/PartViewerGlView.h"
#include "partviewer/PartViewerWidget.h"

#include "cell/Ur3Kinematics.h"

#include <QApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <numbers>

using namespace snapid::widgets::partviewer;

namespace {

const QColor kBackground(236, 239, 243);

bool isBackground(const QImage& image, QPointF at) {
    const QPoint p = at.toPoint();
    if (!image.rect().contains(p)) return true;
    const QColor c = image.pixelColor(p);
    return std::abs(c.red() - kBackground.red()) + std::abs(c.green() - kBackground.green()) +
               std::abs(c.blue() - kBackground.blue()) < 12;
}

// A few pixels around a point: is any of them not background? (edges of thin links)
bool drawnNear(const QImage& image, QPointF at, int radius = 2) {
    for (int dx = -radius; dx <= radius; ++dx)
        for (int dy = -radius; dy <= radius; ++dy)
            if (!isBackground(image, at + QPointF(dx, dy))) return true;
    return false;
}

double drawnFraction(const QImage& image) {
    int drawn = 0, total = 0;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4, ++total)
            if (!isBackground(image, QPointF(x, y))) ++drawn;
    return double(drawn) / total;
}

// Shows a viewer with the shipped robot loaded and the clutter (grid, axes, ghost) off.
std::unique_ptr<PartViewerWidget> shownViewer() {
    auto w = std::make_unique<PartViewerWidget>();
    QSignalSpy loaded(w.get(), &PartViewerWidget::robotLoadFinished);
    w->resize(640, 480);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
    if (!w->robotLoaded() && !loaded.wait(10000)) return nullptr;
    for (auto o : {PartViewerWidget::Overlay::Grid, PartViewerWidget::Overlay::Axes, PartViewerWidget::Overlay::Ghost})
        w->setOverlay(o, false);
    return w;
}

// Pixels in `area` within 2 of `color` on every channel.
int countColor(const QImage& image, const QRect& area, const QColor& color) {
    int n = 0;
    const QRect r = area.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - color.red()) <= 2 && std::abs(c.green() - color.green()) <= 2 &&
                std::abs(c.blue() - color.blue()) <= 2)
                ++n;
        }
    return n;
}

// The force label: its white box and dark red text in `area`.
bool forceLabelIn(const QImage& image, const QRect& area) {
    int box = 0, text = 0;
    const QRect r = area.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() >= 249 && c.green() >= 249 && c.blue() >= 249) ++box;
            if (c.red() > 120 && c.red() < 215 && c.green() < 70 && c.blue() < 70) ++text;
        }
    return box > 60 && text > 10;
}

} // namespace

class TestPartViewer : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true); // QSettings of the test, not the user's
        QCoreApplication::setOrganizationName("SnapID-test");
        QCoreApplication::setApplicationName("tst_partviewer");
    }

    void rendersTheShippedRobotWhereExpected() {
        auto w = shownViewer();
        QVERIFY(w);
        QVERIFY2(w->hasGl(), qPrintable("no OpenGL under xvfb: " + w->glUnavailableReason()));
        QVERIFY(w->robotLoaded());
        QVERIFY(w->loadWarnings().isEmpty());
        w->viewFront();
        const QImage image = w->renderImage();
        QVERIFY(!image.isNull());
        const double scale = double(image.width()) / w->glView()->width();
        auto at = [&](const Eigen::Vector3d& p) { return w->projectToView(p) * scale; };

        // The joints the robot stands at (IK of the nominal start pose), through the DH model.
        const auto q = w->scene().jointAngles();
        const snapid::cell::Ur3Kinematics dh;
        const Eigen::Vector3d base(0, 0, 0.04), shoulder(0, 0, 0.1519);
        QVERIFY2(drawnNear(image, at(base)), "the base housing is drawn");
        QVERIFY2(drawnNear(image, at(shoulder)), "the shoulder is drawn");
        const Eigen::Vector3d flange = dh.forward(q).translation();
        QVERIFY2(drawnNear(image, at(flange)), "the wrist at the forward kinematics is drawn");
        const Eigen::Vector3d female = w->scene().placement().taskInBase().translation() + Eigen::Vector3d(0.0, 0.0, -0.004);
        QVERIFY2(drawnNear(image, at(female)), "the female part is drawn");
        // Background away from the robot: above it and behind its base on the far side.
        QVERIFY(isBackground(image, at(Eigen::Vector3d(-0.35, 0.0, 0.55))));
        QVERIFY(isBackground(image, QPointF(3, 3)));
        QVERIFY(isBackground(image, QPointF(image.width() - 3, 3)));
        const double fraction = drawnFraction(image);
        QVERIFY2(fraction > 0.03 && fraction < 0.7, qPrintable(QString("drawn fraction %1").arg(fraction)));
    }

    void jointAnglesDriveTheRobot() {
        auto w = shownViewer();
        QVERIFY(w && w->hasGl());
        w->setPartOffset({});
        std::array<double, 6> q{0.0, 0.0, 0.0, -1.5707963, 0.0, 0.0}; // arm stretched along -x
        w->setJointAngles(q);
        w->viewTop();
        const QImage before = w->renderImage();
        const int meshes = w->glView()->uploadedMeshCount();
        QVERIFY(meshes > 10);
        const double scale = double(before.width()) / w->glView()->width();
        const Eigen::Vector3d elbow0(-0.24365, 0.0, 0.1519);
        const QPointF p0 = w->projectToView(elbow0) * scale;
        QVERIFY2(drawnNear(before, p0), "elbow drawn at q1 = 0");
        q[0] = std::numbers::pi / 2; // base turned: the elbow swings to -y
        w->setJointAngles(q);
        const QImage after = w->renderImage();
        const QPointF p1 = w->projectToView(Eigen::Vector3d(0.0, -0.24365, 0.1519)) * scale;
        QVERIFY2(drawnNear(after, p1), "elbow drawn at q1 = 90 deg");
        QVERIFY2(!drawnNear(after, p0, 0), "the old elbow place is empty");
        QCOMPARE(w->glView()->uploadedMeshCount(), meshes); // moved, not uploaded again
    }

    // A dock floated out of the main window moves the view to a new top-level: a new GL context.
    void survivesANewContext() {
        QWidget host;
        host.resize(640, 480);
        auto* w = new PartViewerWidget(&host);
        QSignalSpy loaded(w, &PartViewerWidget::robotLoadFinished);
        w->resize(640, 480);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        QVERIFY(w->robotLoaded() || loaded.wait(10000));
        QVERIFY(w->hasGl());
        QVERIFY(drawnFraction(w->renderImage()) > 0.03);
        w->setParent(nullptr);
        w->resize(640, 480);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        const QImage again = w->renderImage();
        delete w;
        QVERIFY(!again.isNull());
        QVERIFY2(drawnFraction(again) > 0.03, "drawn again in the new context");
    }

    void closeUpShowsMillimetreOffsets() {
        auto w = shownViewer();
        QVERIFY(w && w->hasGl());
        w->viewPartsCloseUp();
        QVERIFY(w->followingParts());
        QVERIFY(w->camera().distance_m < 0.3);
        const Eigen::Vector3d partAt = w->scene().placement().partInBase(w->scene().partPose()).translation();
        const QPointF centred = w->projectToView(partAt);
        QVERIFY(std::abs(centred.x() - w->glView()->width() / 2.0) < w->glView()->width() / 4.0);
        snapid::cell::PoseOffset offset;
        offset.dx_mm = 5.0;
        w->setPartOffset(offset);
        const Eigen::Vector3d moved = w->scene().placement().partInBase(w->scene().partPose()).translation();
        const QPointF a = w->projectToView(partAt), b = w->projectToView(moved);
        QVERIFY2(QLineF(a, b).length() > 10.0, "5 mm is well over 10 pixels in the close-up");
        const QImage image = w->renderImage();
        QVERIFY(drawnFraction(image) > 0.2); // the parts fill the view
        // Panning leaves the follow mode.
        QTest::mousePress(w->glView(), Qt::MiddleButton, {}, QPoint(100, 100));
        QTest::mouseMove(w->glView(), QPoint(140, 120));
        QTest::mouseRelease(w->glView(), Qt::MiddleButton, {}, QPoint(140, 120));
        QVERIFY(!w->followingParts());
    }

    // The next trial's target as a green ghost beside the live part, drawn with the ghost toggle off.
    void targetOffsetShowsAGreenGhost() {
        auto w = shownViewer();
        QVERIFY(w && w->hasGl());
        w->setPartOffset({});
        const snapid::cell::PoseOffset offset{.dx_mm = 30.0};
        w->setTargetOffset(offset);
        QVERIFY(w->targetOffset().has_value());
        w->viewPartsCloseUp(); // frames the live part and the target
        const Eigen::Vector3d targetAt =
            w->scene().placement().partInBase(w->scene().placement().startPose(offset)) * Eigen::Vector3d(0, 0, 0.004);
        const QImage with = w->renderImage();
        const double scale = double(with.width()) / w->glView()->width();
        const QPoint p = (w->projectToView(targetAt) * scale).toPoint();
        QVERIFY(with.rect().contains(p));
        const QColor c = with.pixelColor(p);
        QVERIFY2(c.green() > c.red() + 30 && c.green() > c.blue() + 5,
                 qPrintable(QString("target ghost pixel rgb(%1, %2, %3)").arg(c.red()).arg(c.green()).arg(c.blue())));
        const OrbitCamera camera = w->camera();
        w->setTargetOffset(std::nullopt);
        QVERIFY(!w->targetOffset());
        w->setCamera(camera); // the close-up re-centred on the parts: look at the same place again
        const QColor gone = w->renderImage().pixelColor(p);
        QVERIFY2(!(gone.green() > gone.red() + 30),
                 qPrintable(QString("cleared, still rgb(%1, %2, %3)").arg(gone.red()).arg(gone.green()).arg(gone.blue())));
    }

    // The force label and the hook legend are drawn (pixels where they belong), from textures that
    // are uploaded when their text changes, not every frame.
    void forceLabelAndHookLegendShow() {
        auto w = shownViewer();
        QVERIFY(w && w->hasGl());
        w->setPartOffset({});
        w->viewIso();
        QImage image = w->renderImage();
        const double scale = double(image.width()) / w->glView()->width();
        const QRect legendArea(0, int(image.height() - 200 * scale), int(200 * scale), int(200 * scale));
        using snapid::cell::HookPhase;
        QCOMPARE(countColor(image, legendArea, hookLegendColor(HookPhase::Latched)), 0);
        const int prepared = w->glView()->labelUploadCount();
        QVERIFY(prepared >= 1); // prepared with the context, before anything asks for them

        w->setMeasuredWrench({3.0, 0.0, 4.0, 0.0, 0.0, 0.0});
        std::vector<snapid::cell::HookContactState> hooks(4);
        hooks[0].phase = HookPhase::Latched;
        hooks[1].phase = HookPhase::Sliding;
        w->setHookStates(hooks);
        image = w->renderImage();
        const int afterWrench = w->glView()->labelUploadCount();
        const auto label = w->scene().forceLabel();
        QVERIFY(label);
        const QPointF topLeft = forceLabelTopLeft(w->projectToView(label->tip_m)) * scale;
        const QRect labelArea(topLeft.toPoint(), QSize(int(110 * scale), int(24 * scale)));
        QVERIFY2(forceLabelIn(image, labelArea), "the force label's box and text next to the arrow tip");
        for (const auto phase : {HookPhase::Free, HookPhase::Latched, HookPhase::OnRim})
            QVERIFY2(countColor(image, legendArea, hookLegendColor(phase)) > 20,
                     qPrintable(QString("legend swatch of %1").arg(snapid::cell::hookPhaseName(phase))));

        // The same text again: nothing uploaded; new hook phases: the legend stays as it is.
        hooks[2].phase = HookPhase::OnRim;
        w->setHookStates(hooks);
        image = w->renderImage();
        QCOMPARE(w->glView()->labelUploadCount(), afterWrench);
        // A new magnitude: one new texture.
        w->setMeasuredWrench({0.0, 0.0, 12.0, 0.0, 0.0, 0.0});
        image = w->renderImage();
        QCOMPARE(w->glView()->labelUploadCount(), afterWrench + 1);

        // Both off: neither drawn.
        w->clearMeasuredWrench();
        w->setOverlay(PartViewerWidget::Overlay::Hooks, false);
        image = w->renderImage();
        QVERIFY(!forceLabelIn(image, labelArea));
        QCOMPARE(countColor(image, legendArea, hookLegendColor(HookPhase::OnRim)), 0);
        w->setOverlay(PartViewerWidget::Overlay::Hooks, true);
    }

    // A cell at rest sends the same state ~30 times a second: no frame for it (each one costs the
    // whole window's composition on a software renderer); a change draws one.
    void unchangedLiveStateDrawsNoFrame() {
        auto w = shownViewer();
        QVERIFY(w && w->hasGl());
        const std::array<double, 6> q{0.1, -1.2, 1.0, -1.4, -1.5, 0.0};
        const std::array<double, 6> wrench{1.0, 2.0, 30.0, 0.0, 0.0, 0.0};
        std::vector<snapid::cell::HookContactState> hooks(4);
        hooks[0].phase = snapid::cell::HookPhase::Sliding;
        const auto pose = w->scene().placement().startPose({.dx_mm = 1.0});
        auto sendAll = [&](const std::array<double, 6>& f) {
            w->setJointAngles(q);
            w->setPartPose(pose);
            w->setMeasuredWrench(f);
            w->setHookStates(hooks);
        };
        sendAll(wrench);
        const int before = w->glView()->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(w->glView()->frameCount() > before, 5000); // the first state is drawn
        QCoreApplication::processEvents();
        const int drawn = w->glView()->frameCount();
        for (int i = 0; i < 5; ++i) {
            auto jitter = wrench;
            jitter[2] += (i % 2 ? 1 : -1) * 0.005; // sensor noise far below what the arrow shows
            jitter[4] += 0.01;                      // torques are not drawn
            sendAll(jitter);
            QCoreApplication::processEvents();
        }
        QCOMPARE(w->glView()->frameCount(), drawn);
        auto pushed = wrench;
        pushed[2] += 1.0;
        w->setMeasuredWrench(pushed);
        QTRY_VERIFY_WITH_TIMEOUT(w->glView()->frameCount() > drawn, 5000);
        QVERIFY(std::abs(w->scene().forceLabel()->magnitude_N - std::sqrt(1.0 + 4.0 + 31.0 * 31.0)) < 1e-9);
    }

    void overlaysToggleAndPersist() {
        {
            PartViewerWidget w;
            w.setOverlay(PartViewerWidget::Overlay::Ghost, false);
            w.setOverlay(PartViewerWidget::Overlay::Path, false);
        }
        PartViewerWidget again;
        QVERIFY(!again.overlay(PartViewerWidget::Overlay::Ghost));
        QVERIFY(!again.overlay(PartViewerWidget::Overlay::Path));
        QVERIFY(again.overlay(PartViewerWidget::Overlay::Hooks));
        again.setOverlay(PartViewerWidget::Overlay::Ghost, true);
        again.setOverlay(PartViewerWidget::Overlay::Path, true);
        const auto actions = again.viewActions();
        QVERIFY(actions.size() >= 12);
    }

    void missingMeshIsReportedByName() {
        QTemporaryDir dir;
        const QString urdf = dir.filePath("r.urdf");
        std::ofstream(urdf.toStdString())
            << "<?xml version=\"1.0\"?><robot name=\"r\"><link name=\"base_link\"><visual><geometry>"
               "<mesh filename=\"package://nowhere_pkg/meshes/lost.dae\"/></geometry></visual></link></robot>";
        PartViewerWidget w;
        QSignalSpy messages(&w, &PartViewerWidget::loadMessage);
        QSignalSpy done(&w, &PartViewerWidget::robotLoadFinished);
        w.loadRobot(urdf);
        QTRY_VERIFY_WITH_TIMEOUT(!done.isEmpty() && w.robotPath() == urdf && !w.loadWarnings().isEmpty(), 10000);
        QVERIFY(w.loadWarnings().join('\n').contains("meshes/lost.dae"));
        bool named = false;
        for (const auto& m : messages) named = named || m.at(0).toString().contains("lost.dae");
        QVERIFY(named);
    }

    // The browser's current trial as the male part's pose; a live trial wins while it runs.
    void selectionSetsThePose() {
        PartViewerWidget w;
        w.resize(640, 480);
        w.show();
        const snapid::cell::PoseOffset offset{.dx_mm = 3.0, .dtheta_z_deg = -4.0};
        const auto selectedPose = w.scene().placement().startPose(offset);
        const auto nominal = w.scene().placement().startPose();
        snapid::cell::TaskPose live = nominal;
        live.position_mm.z() -= 7.0;
        w.setPartPose(live);

        w.showSelectedTrial("t007", offset);
        QVERIFY(w.scene().partPose().position_mm.isApprox(selectedPose.position_mm));
        QVERIFY(w.scene().partPose().rotation.isApprox(selectedPose.rotation));
        QVERIFY(!w.scene().partPose().position_mm.isApprox(nominal.position_mm));
        QVERIFY(w.overlay(PartViewerWidget::Overlay::Ghost)); // the nominal start pose stays as the ghost
        QVERIFY2(w.caption().contains("t007") && w.caption().contains("3.00"), qPrintable(w.caption()));
        auto* caption = w.findChild<QLabel*>("partViewerCaption");
        QVERIFY(caption && caption->isVisible());

        // A live pose arriving meanwhile does not move the selected part ...
        w.setPartPose(live);
        QVERIFY(w.scene().partPose().position_mm.isApprox(selectedPose.position_mm));
        // ... until a live trial runs; afterwards the selection is back.
        w.setLiveTrialRunning(true);
        QVERIFY(w.scene().partPose().position_mm.isApprox(live.position_mm));
        QVERIFY(w.caption().contains("Live"));
        w.setLiveTrialRunning(false);
        QVERIFY(w.scene().partPose().position_mm.isApprox(selectedPose.position_mm));

        // Clearing the selection returns the part to the cell's pose and hides the caption.
        w.showSelectedTrial({}, std::nullopt);
        QVERIFY(w.scene().partPose().position_mm.isApprox(live.position_mm));
        QVERIFY(w.caption().isEmpty());
        QVERIFY(!caption->isVisible());
    }

    void messageInsteadOfGlWhenSwitchedOff() {
        qputenv("SNAPID_NO_OPENGL", "1");
        PartViewerWidget w;
        qunsetenv("SNAPID_NO_OPENGL");
        checkFallback(w);
    }

    // Registered a second time on the offscreen platform without GLX (tst_partviewer_offscreen).
    void fallbackWithoutGl() {
        if (QGuiApplication::platformName() != "offscreen") QSKIP("runs on the offscreen platform (see CMakeLists.txt)");
        QString why;
        QVERIFY(!PartViewerWidget::openGlAvailable(&why));
        QVERIFY(!why.isEmpty());
        PartViewerWidget w;
        checkFallback(w);
    }

private:
    void checkFallback(PartViewerWidget& w) {
        QSignalSpy messages(&w, &PartViewerWidget::loadMessage);
        QSignalSpy loaded(&w, &PartViewerWidget::robotLoadFinished);
        w.resize(640, 480);
        w.show();
        QVERIFY(!w.hasGl());
        QVERIFY(w.glView() == nullptr);
        auto* label = w.findChild<QLabel*>("partViewerNoGlMessage");
        QVERIFY(label && label->isVisible());
        QVERIFY(label->text().contains("unavailable"));
        QVERIFY(!messages.isEmpty() || messages.wait(5000));
        // Everything a window calls still works.
        QVERIFY(w.robotLoaded() || loaded.wait(10000));
        w.setJointAngles({0.1, -1.2, 1.0, -1.4, -1.5, 0.0});
        w.setPartOffset({2.0, 0.0, 0.0, 0.0, 4.0});
        w.setMeasuredWrench({1, 2, 30, 0, 0, 0});
        w.setRecoveryPath({w.scene().placement().startPose()});
        w.viewPartsCloseUp();
        w.fitAll();
        QTemporaryDir dir;
        QVERIFY(w.exportImage(dir.filePath("nogl.png")));
    }
};

QTEST_MAIN(TestPartViewer)
#include "tst_partviewer.moc"
