// SPDX-License-Identifier: Apache-2.0
// A camera, stream or video file as a source of QImages: capture and conversion on a worker
// thread, the newest frame delivered to the GUI thread (older ones dropped, never queued).
#pragma once

#include "camera/CameraSourceSpec.h"

#include <QElapsedTimer>
#include <QImage>
#include <QObject>
#include <QPointer>
#include <QSize>

#include <deque>
#include <utility>

namespace snapid::widgets {

class CaptureWorker;

class CameraSource : public QObject {
    Q_OBJECT
public:
    enum class State {
        Closed,  ///< nothing open (also after close())
        Opening, ///< the worker is opening the source (a stream may take seconds)
        Playing, ///< frames arrive
        Ended,   ///< a video file reached its end with looping off; the last frame stays
        Failed,  ///< the source could not be opened or stopped; errorMessage() says why
    };
    Q_ENUM(State)
    /// What a video file does at its end.
    enum class EndOfFile { Loop, Stop };
    Q_ENUM(EndOfFile)

    explicit CameraSource(QObject* parent = nullptr);
    /// Stops the capture; waits for it briefly (a stream stuck in a network call is abandoned).
    ~CameraSource() override;

    /// Opens `source` on the worker thread (closing what was open); the outcome is announced
    /// by opened() and frames, or by errorOccurred(). Never blocks the calling thread.
    void open(const CameraSourceSpec& source);
    /// Stops the capture (without waiting for the worker); the last frame is kept.
    void close();

    State state() const { return _state; }
    /// True while frames arrive (Playing).
    bool isOpen() const { return _state == State::Playing; }
    CameraSourceSpec source() const { return _source; }
    QString errorMessage() const { return _error; }

    /// The newest frame delivered (null before the first); an RGB888 image the caller may keep.
    QImage latestFrame() const { return _latest; }
    /// Its number: 0 for the first frame since open(), counting on across loops of a file.
    qint64 latestFrameNumber() const { return _latestNumber; }
    /// The size of the source's frames (empty until opened).
    QSize frameSize() const { return _frameSize; }
    /// The rate the source announces (0: it does not say).
    double nominalFrameRate_hz() const { return _nominalRate_hz; }
    /// The rate frames were read over the last second (0 until two frames were read).
    double measuredFrameRate_hz() const;
    /// Frames delivered to this thread since open(), and frames dropped because a newer one
    /// arrived before this thread took the previous one.
    qint64 deliveredFrames() const { return _delivered; }
    qint64 droppedFrames() const;

    void setEndOfFile(EndOfFile behaviour);
    EndOfFile endOfFile() const { return _endOfFile; }

signals:
    void stateChanged(snapid::widgets::CameraSource::State state);
    void opened(QSize frameSize, double nominalRate_hz);
    /// A new frame (the newest; frames between two of these were dropped).
    void frameArrived(const QImage& frame);
    /// A video file ended (looping off).
    void endOfStream();
    /// The message names the source: "cannot open video file /x/y.avi: no such file".
    void errorOccurred(const QString& message);

private:
    void setState(State state);
    void detachWorker();
    void takeFrame(int generation);

    CameraSourceSpec _source;
    State _state = State::Closed;
    QString _error;
    EndOfFile _endOfFile = EndOfFile::Loop;
    QPointer<CaptureWorker> _worker;
    int _generation = 0; // ignores late signals of a worker that was closed
    QImage _latest;
    qint64 _latestNumber = -1;
    QSize _frameSize;
    double _nominalRate_hz = 0.0;
    qint64 _delivered = 0;
    qint64 _droppedBefore = 0; // of workers already detached since open()
    QElapsedTimer _clock;
    std::deque<std::pair<qint64, qint64>> _recentFrames; // (ms since open, frame number), last second
};

} // namespace snapid::widgets
