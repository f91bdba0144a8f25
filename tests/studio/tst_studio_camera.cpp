// SPDX-License-Identifier: Apache-2.0
// The Camera dock in the Studio: it plays a generated video, and while it is open the window's
// trial snapshot is the camera's frame; closed (or never opened) it is the 3-D viewer's render.
// Snapshot stores the frame as the current trial's trials/<id>.jpg and the trial browser shows it.
#include "GuiTestBase.h"

#include "MainWindow.h"
#include "TestVideo.h"
#include "ViewDock.h"

#include "camera/CameraSource.h"
#include "camera/CameraView.h"
#include "method/Dataset.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialSnapshotPreview.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QtTest>

using snapid::studio::MainWindow;
using snapid::test::TestVideoPattern;
using snapid::widgets::CameraSource;
using snapid::widgets::CameraView;

namespace {
constexpr int kVideoFrames = 12;

QDockWidget* cameraDock(const MainWindow& window) { return window.findChild<QDockWidget*>(QStringLiteral("camera")); }

// Shows the Camera dock as a user does (View menu toggle) and opens `video` in it.
CameraView* openVideo(MainWindow& window, const QString& video) {
    QDockWidget* dock = cameraDock(window);
    if (!dock) return nullptr;
    if (dock->isHidden()) dock->toggleViewAction()->trigger();
    auto* view = dock->findChild<CameraView*>(QStringLiteral("cameraView"));
    if (!view) return nullptr;
    view->sourceEdit()->clear();
    QTest::keyClicks(view->sourceEdit(), video);
    QTest::mouseClick(view->openButton(), Qt::LeftButton);
    return view;
}
} // namespace

class TestStudioCamera : public snapid::test::GuiTestBase {
    Q_OBJECT
private slots:
    void initTestCase() {
        setUpIsolatedSettings(QStringLiteral("tst_studio_camera"));
        QVERIFY(_temp.isValid());
        _video = _temp.filePath(QStringLiteral("cell-camera.avi"));
        const QString error = snapid::test::writeTestVideo(_video, _pattern, kVideoFrames, 25.0);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        _projectFolder = _temp.filePath(QStringLiteral("project"));
        writeProjectWithDataset(_projectFolder, QStringLiteral("Camera project"));
    }

    void init() {
        QSettings().clear();
        dialogs().clear();
    }

    void withoutACameraTheSnapshotIsTheViewersRender() {
        MainWindow window;
        window.setInteractive(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QDockWidget* dock = cameraDock(window);
        QVERIFY(dock);
        QVERIFY(dock->isHidden()); // a virtual cell has no camera: shown on demand
        const QImage viewer = window.dock(QStringLiteral("partViewer"))->renderImage();
        const QImage snapshot = window.trialSnapshot();
        QCOMPARE(snapshot.isNull(), viewer.isNull());
        QCOMPARE(snapshot.size(), viewer.size());
    }

    void theCameraDockPlaysTheVideoAndGivesTheSnapshot() {
        MainWindow window;
        window.setInteractive(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        CameraView* view = openVideo(window, _video);
        QVERIFY(view);
        QVERIFY(cameraDock(window)->isVisible());
        CameraSource* source = view->source();
        QTRY_VERIFY_WITH_TIMEOUT(source->isOpen() && source->latestFrameNumber() >= 2, 5000);
        QCOMPARE(source->frameSize(), _pattern.size);

        const QImage snapshot = window.trialSnapshot();
        QCOMPARE(snapshot, source->latestFrame());
        QCOMPARE(snapshot.size(), _pattern.size);
        QVERIFY(snapshot.pixel(_pattern.markerCentre()) != 0);
        QVERIFY(snapid::test::coloursClose(snapshot.pixel(_pattern.markerCentre()), TestVideoPattern::kMarker, 40));
        QCOMPARE(_pattern.frameIndexOf(snapshot), int(source->latestFrameNumber() % kVideoFrames));
        // The video plays on: a later snapshot is a later frame.
        const qint64 first = source->latestFrameNumber();
        QTRY_VERIFY_WITH_TIMEOUT(source->latestFrameNumber() > first, 3000);
        QCOMPARE(_pattern.frameIndexOf(window.trialSnapshot()), int(source->latestFrameNumber() % kVideoFrames));
        // The trial's JPEG: the frame taken now, encoded on the pool (the wizard's trials/<id>.jpg).
        QFuture<std::string> jpeg = window.trialSnapshotJpeg();
        jpeg.waitForFinished();
        const std::string bytes = jpeg.result();
        QCOMPARE(bytes.substr(0, 2), std::string("\xFF\xD8"));
        const QImage decoded = QImage::fromData(QByteArray::fromStdString(bytes), "JPG");
        QCOMPARE(decoded.size(), _pattern.size);
        QVERIFY(snapid::test::coloursClose(decoded.pixel(_pattern.markerCentre()), TestVideoPattern::kMarker, 40));

        // Closed: the window falls back to the 3-D viewer's render.
        QTest::mouseClick(view->closeButton(), Qt::LeftButton);
        QVERIFY(!source->isOpen());
        const QImage viewer = window.dock(QStringLiteral("partViewer"))->renderImage();
        const QImage fallback = window.trialSnapshot();
        QCOMPARE(fallback.isNull(), viewer.isNull());
        QCOMPARE(fallback.size(), viewer.size());
        QVERIFY(fallback.size() != _pattern.size);
    }

    void aSnapshotIsStoredForTheCurrentTrialAndShownInTheBrowser() {
        MainWindow window;
        window.setInteractive(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openProject(_projectFolder));
        QVERIFY(window.dataset() && !window.dataset()->trials.empty());
        const QString trialId = QString::fromStdString(window.dataset()->trials.front().id);
        window.selection().selectOne(trialId);

        CameraView* view = openVideo(window, _video);
        QVERIFY(view);
        QTRY_VERIFY_WITH_TIMEOUT(view->snapshotButton()->isEnabled(), 5000);
        QSignalSpy stored(view, &CameraView::snapshotStored);
        QTest::mouseClick(view->snapshotButton(), Qt::LeftButton);
        QCOMPARE(stored.count(), 1);
        const QString expected = QDir(_projectFolder).filePath(QStringLiteral("datasets/train/trials/%1.jpg").arg(trialId));
        QCOMPARE(QDir::cleanPath(stored.first().at(1).toString()), QDir::cleanPath(expected));
        const QImage back(expected);
        QCOMPARE(back.size(), _pattern.size);
        QVERIFY(_pattern.frameIndexOf(back) >= 0);

        auto* browser = window.dock(QStringLiteral("trialBrowser"))->findChild<snapid::widgets::TrialBrowserWidget*>();
        QVERIFY(browser);
        auto* preview = browser->snapshotPreview();
        QVERIFY(preview->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!preview->image().isNull(), 3000);
        QCOMPARE(preview->trialId(), trialId);
        QCOMPARE(_pattern.frameIndexOf(preview->image().scaled(_pattern.size)), _pattern.frameIndexOf(back));

        // The user guide's picture: SNAPID_CAMERA_SCREENSHOT=FILE.png writes the window as it is now.
        const QString screenshot = qEnvironmentVariable("SNAPID_CAMERA_SCREENSHOT");
        if (!screenshot.isEmpty()) {
            window.resizeDocks({cameraDock(window)}, {window.height() * 45 / 100}, Qt::Vertical);
            QTest::qWait(300);
            QVERIFY(window.grab().save(screenshot));
        }
    }

private:
    QTemporaryDir _temp;
    QString _video;
    QString _projectFolder;
    TestVideoPattern _pattern{QSize(640, 480)};
};

QTEST_MAIN(TestStudioCamera)
#include "tst_studio_camera.moc"
