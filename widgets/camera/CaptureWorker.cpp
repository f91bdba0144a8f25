// SPDX-License-Identifier: Apache-2.0
#include "camera/CaptureWorker.h"

#include "camera/FrameConversion.h"

#include <QFileInfo>
#include <QMutexLocker>

#include <opencv2/videoio.hpp>

namespace snapid::widgets {

namespace {
// A file that announces no usable rate plays at this one.
constexpr double kFallbackFileRate_hz = 25.0;
constexpr double kMaxPlausibleRate_hz = 240.0;

bool openCapture(cv::VideoCapture& capture, const CameraSourceSpec& source) {
    switch (source.kind) {
    case CameraSourceSpec::Kind::Device: return capture.open(source.deviceIndex, cv::CAP_ANY);
    case CameraSourceSpec::Kind::Stream: return capture.open(source.location.toStdString(), cv::CAP_ANY);
    case CameraSourceSpec::Kind::File:
        // FFmpeg reads every common container the same way on every machine; the other back-ends
        // (GStreamer, image sequences) are the fallback.
        return capture.open(source.location.toStdString(), cv::CAP_FFMPEG) ||
               capture.open(source.location.toStdString(), cv::CAP_ANY);
    case CameraSourceSpec::Kind::None: break;
    }
    return false;
}
} // namespace

CaptureWorker::CaptureWorker(const CameraSourceSpec& source, bool loopFiles)
    : _source(source), _loopFiles(loopFiles) {
    setObjectName(QStringLiteral("cameraCapture"));
}

CaptureWorker::~CaptureWorker() {
    requestStop();
    wait();
}

void CaptureWorker::requestStop() {
    {
        const std::lock_guard lock(_stopMutex);
        _stop = true;
    }
    _stopCondition.notify_all();
}

bool CaptureWorker::sleepUntil(std::chrono::steady_clock::time_point due) {
    std::unique_lock lock(_stopMutex);
    return !_stopCondition.wait_until(lock, due, [this] { return _stop.load(); });
}

QImage CaptureWorker::takeLatestFrame(qint64* number) {
    const QMutexLocker lock(&_frameMutex);
    _notificationPending = false;
    if (number) *number = _latestNumber;
    return _latest;
}

bool CaptureWorker::publish(const QImage& image) {
    {
        const QMutexLocker lock(&_frameMutex);
        _latest = image;
        _latestNumber = _nextNumber++;
    }
    // One notification in flight at most: while the GUI has not taken the last frame, newer
    // frames replace it (counted as dropped) instead of piling up in the event queue.
    if (_notificationPending.exchange(true)) ++_dropped;
    else emit frameReady();
    return true;
}

void CaptureWorker::run() {
    const bool isFile = _source.kind == CameraSourceSpec::Kind::File;
    if (isFile && !QFileInfo::exists(_source.location)) {
        emit failed(tr("cannot open %1: no such file").arg(_source.description()));
        return;
    }
    cv::VideoCapture capture;
    try {
        if (!openCapture(capture, _source) || !capture.isOpened()) {
            emit failed(tr("cannot open %1").arg(_source.description()));
            return;
        }
    } catch (const cv::Exception& e) {
        emit failed(tr("cannot open %1: %2").arg(_source.description(), QString::fromStdString(e.what())));
        return;
    }

    double nominalRate_hz = capture.get(cv::CAP_PROP_FPS);
    if (!(nominalRate_hz > 0.0 && nominalRate_hz <= kMaxPlausibleRate_hz)) nominalRate_hz = 0.0;
    // A camera or a stream paces itself (read() waits for the next frame); a file is read as fast
    // as the disk allows, so it is played at its own rate.
    const double fileRate_hz = nominalRate_hz > 0.0 ? nominalRate_hz : kFallbackFileRate_hz;
    const auto framePeriod = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / fileRate_hz));

    cv::Mat frame;
    bool first = true;
    auto due = std::chrono::steady_clock::now();
    while (!_stop) {
        bool got = false;
        try {
            got = capture.read(frame) && !frame.empty();
        } catch (const cv::Exception& e) {
            emit failed(tr("cannot read %1: %2").arg(_source.description(), QString::fromStdString(e.what())));
            return;
        }
        if (!got) {
            if (first) {
                emit failed(tr("cannot read a frame from %1").arg(_source.description()));
                return;
            }
            if (!isFile) {
                emit failed(tr("%1 stopped delivering frames").arg(_source.description()));
                return;
            }
            if (!_loopFiles) {
                emit endOfStream();
                return;
            }
            // Reopening rewinds every container; seeking to frame 0 does not work in all of them.
            capture.release();
            if (!openCapture(capture, _source) || !capture.isOpened()) {
                emit failed(tr("cannot open %1 again to loop it").arg(_source.description()));
                return;
            }
            continue;
        }
        QString error;
        const QImage image = frameToImage(frame, &error);
        if (image.isNull()) {
            emit failed(tr("%1: %2").arg(_source.description(), error));
            return;
        }
        if (first) {
            emit opened(image.size(), nominalRate_hz);
            first = false;
        }
        publish(image);
        if (isFile) {
            due += framePeriod;
            const auto now = std::chrono::steady_clock::now();
            if (due < now - framePeriod) due = now; // fell behind (a slow disk): do not race to catch up
            if (!sleepUntil(due)) return;
        }
    }
}

} // namespace snapid::widgets
