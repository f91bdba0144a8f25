// SPDX-License-Identifier: Apache-2.0
// The capture thread behind CameraSource: opens the source, reads and converts frames, and keeps
// only the newest one (a slow GUI drops frames instead of queueing them).
#pragma once

#include "camera/CameraSourceSpec.h"

#include <QImage>
#include <QMutex>
#include <QSize>
#include <QThread>

#include <atomic>
#include <condition_variable>
#include <mutex>

namespace snapid::widgets {

class CaptureWorker : public QThread {
    Q_OBJECT
public:
    CaptureWorker(const CameraSourceSpec& source, bool loopFiles);
    ~CaptureWorker() override;

    /// Ends the capture loop soon (within one frame); never blocks.
    void requestStop();
    void setLoopFiles(bool loop) { _loopFiles = loop; }

    /// The newest frame and its number (0 = the first frame read since the source opened,
    /// counting on across loops of a file). Clears the pending frameReady notification.
    QImage takeLatestFrame(qint64* number);
    /// Frames overwritten before the GUI took them.
    qint64 droppedFrames() const { return _dropped; }

signals:
    /// The source delivers frames of this size; `nominalRate_hz` is what it announces (0: unknown).
    void opened(QSize size, double nominalRate_hz);
    /// A new frame waits in takeLatestFrame(); not emitted again until it is taken.
    void frameReady();
    /// A video file ended and looping is off.
    void endOfStream();
    /// The source cannot be opened or stopped delivering; the message names it.
    void failed(const QString& message);

protected:
    void run() override;

private:
    bool publish(const QImage& image);
    /// Sleeps until `due` or until requestStop(); false when stopped.
    bool sleepUntil(std::chrono::steady_clock::time_point due);

    const CameraSourceSpec _source;
    std::atomic<bool> _loopFiles;
    std::atomic<bool> _stop{false};
    std::mutex _stopMutex;
    std::condition_variable _stopCondition;

    QMutex _frameMutex;
    QImage _latest;
    qint64 _latestNumber = -1;
    qint64 _nextNumber = 0;
    std::atomic<bool> _notificationPending{false};
    std::atomic<qint64> _dropped{0};
};

} // namespace snapid::widgets
