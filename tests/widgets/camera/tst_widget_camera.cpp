// SPDX-License-Identifier: Apache-2.0
// The camera pipeline on a generated video: frames arrive whole, in RGB order and in sequence,
// newest-only when the GUI is slow; end of file loops or stops; a bad source is named; the view
// shows the picture with its aspect kept; snapshots are stored as trials/<id>.jpg and shown by
// the trial browser.
#include "TestVideo.h"
#include "TrialFixtures.h"

#include "camera/CameraFrameDisplay.h"
#include "camera/CameraSource.h"
#include "camera/CameraSourceSpec.h"
#include "camera/CameraView.h"
#include "camera/FrameConversion.h"
#include "camera/TrialSnapshotWriter.h"
#include "common/TrialSelection.h"
#include "trialbrowser/TrialBrowserWidget.h"
#include "trialbrowser/TrialSnapshotPreview.h"

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <opencv2/core.hpp>

using snapid::test::coloursClose;
using snapid::test::TestVideoPattern;
using snapid::widgets::CameraSource;
using snapid::widgets::CameraSourceSpec;
using snapid::widgets::CameraView;

namespace {
constexpr int kVideoFrames = 12;
constexpr int kJpegTolerance = 40; // per channel, after two JPEG passes (the video and the snapshot)

// Checks one delivered frame against the pattern: size, format, RGB order, its index.
QString frameProblem(const QImage& frame, qint64 number, const TestVideoPattern& pattern) {
    if (frame.size() != pattern.size)
        return QStringLiteral("size %1x%2").arg(frame.width()).arg(frame.height());
    if (frame.format() != QImage::Format_RGB888) return QStringLiteral("format %1").arg(int(frame.format()));
    const QRgb marker = frame.pixel(pattern.markerCentre());
    if (!coloursClose(marker, TestVideoPattern::kMarker, kJpegTolerance))
        return QStringLiteral("marker colour #%1 (red expected: BGR swapped?)").arg(marker, 6, 16);
    const int index = pattern.frameIndexOf(frame);
    if (index != int(number % kVideoFrames))
        return QStringLiteral("frame %1 shows pattern %2, expected %3").arg(number).arg(index).arg(number % kVideoFrames);
    return {};
}
} // namespace

class TestWidgetCamera : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, _settingsDir.path());
        QCoreApplication::setOrganizationName(QStringLiteral("SnapIDTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_widget_camera"));
        QVERIFY(_dir.isValid());
        _video = _dir.filePath(QStringLiteral("pattern.avi"));
        const QString error = snapid::test::writeTestVideo(_video, _pattern, kVideoFrames, 25.0);
        QVERIFY2(error.isEmpty(), qPrintable(error));
    }

    void init() { QSettings().clear(); }

    void sourceTextIsParsed() {
        const CameraSourceSpec device = CameraSourceSpec::parse(QStringLiteral(" 1 "));
        QCOMPARE(device.kind, CameraSourceSpec::Kind::Device);
        QCOMPARE(device.deviceIndex, 1);
        QCOMPARE(device.description(), QStringLiteral("camera device 1"));
        const CameraSourceSpec stream = CameraSourceSpec::parse(QStringLiteral("rtsp://cell-camera/live"));
        QCOMPARE(stream.kind, CameraSourceSpec::Kind::Stream);
        QCOMPARE(stream.description(), QStringLiteral("stream rtsp://cell-camera/live"));
        const CameraSourceSpec file = CameraSourceSpec::parse(QStringLiteral("file:///x/y.avi"));
        QCOMPARE(file.kind, CameraSourceSpec::Kind::File);
        QCOMPARE(file.description(), QStringLiteral("video file /x/y.avi"));
        QCOMPARE(CameraSourceSpec::parse(QStringLiteral("/x/2024.avi")).kind, CameraSourceSpec::Kind::File);
        QCOMPARE(CameraSourceSpec::parse(QStringLiteral("  ")).kind, CameraSourceSpec::Kind::None);
    }

    void conversionIsRgbAndADeepCopy() {
        // An odd width: QImage rows are padded to 4 bytes, cv::Mat rows are not.
        cv::Mat bgr(3, 5, CV_8UC3, cv::Scalar(255, 0, 0)); // blue in OpenCV's BGR order
        bgr.at<cv::Vec3b>(1, 2) = cv::Vec3b(0, 0, 255);    // one red pixel
        QImage image = snapid::widgets::frameToImage(bgr);
        QCOMPARE(image.size(), QSize(5, 3));
        QCOMPARE(image.pixel(0, 0), qRgb(0, 0, 255));
        QCOMPARE(image.pixel(2, 1), qRgb(255, 0, 0));
        bgr.setTo(cv::Scalar(0, 255, 0)); // the capture reuses its buffer: the image must not change
        QCOMPARE(image.pixel(0, 0), qRgb(0, 0, 255));

        const cv::Mat grey(2, 3, CV_8UC1, cv::Scalar(77));
        QCOMPARE(snapid::widgets::frameToImage(grey).pixel(2, 1), qRgb(77, 77, 77));
        const cv::Mat bgra(2, 2, CV_8UC4, cv::Scalar(10, 20, 30, 0));
        QCOMPARE(snapid::widgets::frameToImage(bgra).pixel(1, 1), qRgb(30, 20, 10));
        QString error;
        QVERIFY(snapid::widgets::frameToImage(cv::Mat(2, 2, CV_32FC3), &error).isNull());
        QVERIFY2(error.contains(QLatin1String("unsupported frame format")), qPrintable(error));
    }

    void playsAVideoFileFrameByFrame() {
        CameraSource source;
        QSignalSpy opened(&source, &CameraSource::opened);
        QSignalSpy frames(&source, &CameraSource::frameArrived);
        QStringList problems;
        connect(&source, &CameraSource::frameArrived, this, [&](const QImage& frame) {
            const QString problem = frameProblem(frame, source.latestFrameNumber(), _pattern);
            if (!problem.isEmpty()) problems << problem;
        });
        source.open(CameraSourceSpec::file(_video));
        QCOMPARE(source.state(), CameraSource::State::Opening);
        QVERIFY(opened.wait(5000));
        QCOMPARE(opened.first().at(0).toSize(), _pattern.size);
        QCOMPARE(source.frameSize(), _pattern.size);
        QCOMPARE(source.nominalFrameRate_hz(), 25.0);
        QVERIFY(source.isOpen());
        // Looping is the default: the numbers go on past the file's end, the pattern starts again.
        QTRY_VERIFY_WITH_TIMEOUT(source.latestFrameNumber() >= kVideoFrames + 3, 8000);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QStringLiteral("; "))));
        QVERIFY(frames.count() >= kVideoFrames); // an idle GUI thread takes (almost) every frame
        QVERIFY(source.measuredFrameRate_hz() > 0.0);

        QSignalSpy states(&source, &CameraSource::stateChanged);
        source.close();
        QCOMPARE(source.state(), CameraSource::State::Closed);
        QVERIFY(!source.isOpen());
        QVERIFY(!source.latestFrame().isNull()); // the last picture stays
        frames.clear();
        QTest::qWait(300); // nothing more may arrive after close()
        QCOMPARE(frames.count(), 0);
    }

    void stopsAtTheEndWhenNotLooping() {
        CameraSource source;
        source.setEndOfFile(CameraSource::EndOfFile::Stop);
        QSignalSpy ended(&source, &CameraSource::endOfStream);
        source.open(CameraSourceSpec::file(_video));
        QVERIFY(ended.wait(8000));
        QCOMPARE(source.state(), CameraSource::State::Ended);
        QCOMPARE(source.latestFrameNumber(), qint64(kVideoFrames - 1));
        QCOMPARE(_pattern.frameIndexOf(source.latestFrame()), kVideoFrames - 1);
    }

    void aSlowGuiGetsTheNewestFrameNotAQueue() {
        CameraSource source;
        QSignalSpy frames(&source, &CameraSource::frameArrived);
        source.open(CameraSourceSpec::file(_video));
        QVERIFY(frames.wait(5000));
        frames.clear();
        const qint64 before = source.latestFrameNumber();
        QThread::msleep(400); // a busy GUI thread: ~10 frames are read meanwhile
        QCoreApplication::processEvents();
        QVERIFY2(frames.count() <= 2, qPrintable(QString::number(frames.count())));
        QVERIFY(source.latestFrameNumber() >= before + 5); // it jumped to the newest
        QVERIFY(source.droppedFrames() >= 3);
        QVERIFY(frameProblem(source.latestFrame(), source.latestFrameNumber(), _pattern).isEmpty());
    }

    void aBadSourceIsNamedInTheError() {
        CameraSource source;
        QSignalSpy errors(&source, &CameraSource::errorOccurred);
        source.open(CameraSourceSpec::parse(QStringLiteral("/x/y.avi")));
        QVERIFY(errors.wait(5000));
        const QString message = errors.first().at(0).toString();
        QVERIFY2(message.startsWith(QLatin1String("cannot open video file /x/y.avi")), qPrintable(message));
        QCOMPARE(source.state(), CameraSource::State::Failed);
        QCOMPARE(source.errorMessage(), message);

        // A file that is there but is no video.
        const QString notVideo = _dir.filePath(QStringLiteral("notes.avi"));
        QFile file(notVideo);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("not a video\n");
        file.close();
        errors.clear();
        source.open(CameraSourceSpec::file(notVideo));
        QVERIFY(errors.wait(5000));
        QVERIFY2(errors.first().at(0).toString().contains(notVideo), qPrintable(errors.first().at(0).toString()));

        errors.clear();
        source.open(CameraSourceSpec::parse(QString()));
        QCOMPARE(errors.count(), 1);
    }

    void theViewShowsTheFrameWithItsAspect() {
        CameraView view;
        QCOMPARE(view.objectName(), QStringLiteral("cameraView"));
        view.resize(900, 500); // wider than 4:3: bars left and right
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        QVERIFY(!view.closeButton()->isEnabled());
        QVERIFY(!view.snapshotButton()->isEnabled());
        view.sourceEdit()->setText(_video);
        QTest::mouseClick(view.openButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!view.frameDisplay()->frame().isNull(), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(view.statusText().contains(QStringLiteral("160 × 120")), 3000);
        QVERIFY2(view.statusText().contains(_video), qPrintable(view.statusText()));
        QVERIFY(view.closeButton()->isEnabled());
        QVERIFY(view.snapshotButton()->isEnabled());

        const QRect shown = view.frameDisplay()->frameRect();
        const QSize area = view.frameDisplay()->size();
        QVERIFY(shown.height() == area.height() || shown.width() == area.width());
        QVERIFY(qAbs(double(shown.width()) / shown.height() - 4.0 / 3.0) < 0.02);
        QVERIFY(qAbs(shown.center().x() - area.width() / 2) <= 1);
        // On screen: the marker is red where the scaled frame puts it, the bars are not.
        const QImage screen = view.frameDisplay()->grab().toImage();
        const double scale = double(shown.width()) / _pattern.size.width();
        const QPoint marker = shown.topLeft() + _pattern.markerCentre() * scale;
        QVERIFY(coloursClose(screen.pixel(marker * screen.devicePixelRatio()), TestVideoPattern::kMarker, kJpegTolerance));
        if (shown.left() > 2) QVERIFY(!coloursClose(screen.pixel(1, area.height() / 2), TestVideoPattern::kBackground, 8));

        QTest::mouseClick(view.closeButton(), Qt::LeftButton);
        QCOMPARE(view.source()->state(), CameraSource::State::Closed);
        QCOMPARE(view.statusText(), QStringLiteral("Closed"));
        // The source that worked is remembered for the next start; so is the loop setting.
        view.loopBox()->setChecked(false);
        CameraView next;
        QCOMPARE(next.sourceEdit()->text(), _video);
        QVERIFY(!next.loopBox()->isChecked());
        QCOMPARE(next.source()->endOfFile(), CameraSource::EndOfFile::Stop);
    }

    void theViewNamesABadPath() {
        CameraView view;
        view.sourceEdit()->setText(QStringLiteral("/x/y.avi"));
        QTest::mouseClick(view.openButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(view.statusText().contains(QStringLiteral("cannot open video file /x/y.avi")), 5000);
        QCOMPARE(view.source()->state(), CameraSource::State::Failed);
    }

    void aSnapshotIsStoredAsTheTrialsJpg() {
        QTemporaryDir dataset;
        CameraSource source;
        QSignalSpy frames(&source, &CameraSource::frameArrived);
        source.open(CameraSourceSpec::file(_video));
        QVERIFY(frames.wait(5000));
        const QImage frame = source.latestFrame();
        source.close();

        const QString path = snapid::widgets::writeTrialSnapshot(frame, dataset.path(), QStringLiteral("p001"));
        QCOMPARE(path, QDir(dataset.path()).filePath(QStringLiteral("trials/p001.jpg")));
        QCOMPARE(QDir(dataset.filePath(QStringLiteral("trials"))).entryList(QDir::Files | QDir::Hidden),
                 QStringList{QStringLiteral("p001.jpg")}); // no temporary left behind
        const QImage back(path);
        QCOMPARE(back.size(), frame.size());
        QVERIFY(coloursClose(back.pixel(_pattern.markerCentre()), frame.pixel(_pattern.markerCentre()), 16));
        QCOMPARE(_pattern.frameIndexOf(back), _pattern.frameIndexOf(frame));
        // Storing again replaces it whole.
        snapid::widgets::writeTrialSnapshot(_pattern.frame(5), dataset.path(), QStringLiteral("p001"));
        QCOMPARE(_pattern.frameIndexOf(QImage(path)), 5);

        bool threw = false;
        try {
            snapid::widgets::writeTrialSnapshot(frame, dataset.path(), QStringLiteral("../evil"));
        } catch (const std::exception& e) {
            threw = QString::fromUtf8(e.what()).contains(QLatin1String("'../evil'"));
        }
        QVERIFY(threw);
        threw = false;
        try {
            snapid::widgets::writeTrialSnapshot(QImage(), dataset.path(), QStringLiteral("p002"));
        } catch (const std::exception& e) {
            threw = QString::fromUtf8(e.what()).contains(QLatin1String("p002.jpg"));
        }
        QVERIFY(threw);
    }

    void theSnapshotButtonStoresTheCurrentTrial() {
        QTemporaryDir dataset;
        snapid::widgets::TrialSelection selection;
        CameraView view;
        view.setSelection(&selection);
        view.setDatasetFolder(dataset.path());
        view.sourceEdit()->setText(_video);
        QTest::mouseClick(view.openButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(view.snapshotButton()->isEnabled(), 5000);

        // No current trial: nothing written, the status says why.
        QTest::mouseClick(view.snapshotButton(), Qt::LeftButton);
        QVERIFY2(view.statusText().contains(QLatin1String("No current trial")), qPrintable(view.statusText()));

        selection.selectOne(QStringLiteral("t07"));
        QSignalSpy stored(&view, &CameraView::snapshotStored);
        QTest::mouseClick(view.snapshotButton(), Qt::LeftButton);
        QCOMPARE(stored.count(), 1);
        QCOMPARE(stored.first().at(0).toString(), QStringLiteral("t07"));
        const QString path = dataset.filePath(QStringLiteral("trials/t07.jpg"));
        QCOMPARE(stored.first().at(1).toString(), path);
        const QImage back(path);
        QCOMPARE(back.size(), _pattern.size);
        QVERIFY(_pattern.frameIndexOf(back) >= 0);
        QVERIFY(view.statusText().contains(QLatin1String("t07")));
    }

    void theTrialBrowserShowsTheSnapshot() {
        QTemporaryDir folder;
        snapid::widgets::writeTrialSnapshot(_pattern.frame(7), folder.path(), QStringLiteral("p001"));
        snapid::Dataset dataset = snapid::testing::datasetOf(
            "camera test", {snapid::testing::labelledTrial("p001"), snapid::testing::labelledTrial("p002")});
        snapid::widgets::TrialSelection selection;
        snapid::widgets::TrialBrowserWidget browser;
        browser.setSelection(&selection);
        browser.setDataset(&dataset);
        browser.resize(500, 700);
        browser.show();
        QVERIFY(QTest::qWaitForWindowExposed(&browser));
        auto* preview = browser.snapshotPreview();
        QVERIFY(!preview->isVisible()); // no folder known: nothing to show

        browser.setDatasetFolder(folder.path());
        QVERIFY(preview->isVisible());
        QSignalSpy shown(preview, &snapid::widgets::TrialSnapshotPreview::snapshotShown);
        selection.selectOne(QStringLiteral("p001"));
        QTRY_VERIFY_WITH_TIMEOUT(!preview->image().isNull(), 3000);
        QCOMPARE(preview->trialId(), QStringLiteral("p001"));
        QCOMPARE(shown.last().at(0).toString(), QStringLiteral("p001"));
        QCOMPARE(shown.last().at(1).toBool(), true);
        QCOMPARE(_pattern.frameIndexOf(preview->image()), 7);
        // ... and on screen: the red marker is drawn somewhere in the preview.
        const QImage screen = preview->grab().toImage();
        bool red = false;
        for (int y = 0; y < screen.height() && !red; y += 2)
            for (int x = 0; x < screen.width() && !red; x += 2)
                red = coloursClose(screen.pixel(x, y), TestVideoPattern::kMarker, kJpegTolerance);
        QVERIFY(red);

        selection.selectOne(QStringLiteral("p002"));
        QTRY_COMPARE_WITH_TIMEOUT(shown.last().at(0).toString(), QStringLiteral("p002"), 3000);
        QCOMPARE(shown.last().at(1).toBool(), false);
        QVERIFY(preview->image().isNull());

        // A snapshot written later shows once the browser re-reads (a dataset reload does that).
        snapid::widgets::writeTrialSnapshot(_pattern.frame(3), folder.path(), QStringLiteral("p002"));
        browser.setDataset(&dataset);
        QTRY_VERIFY_WITH_TIMEOUT(!preview->image().isNull(), 3000);
        QCOMPARE(_pattern.frameIndexOf(preview->image()), 3);

        browser.setDatasetFolder(QString());
        QVERIFY(!preview->isVisible());
    }

private:
    QTemporaryDir _settingsDir;
    QTemporaryDir _dir;
    QString _video;
    TestVideoPattern _pattern;
};

QTEST_MAIN(TestWidgetCamera)
#include "tst_widget_camera.moc"
