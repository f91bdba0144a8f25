// SPDX-License-Identifier: Apache-2.0
#include "camera/CameraSource.h"

#include "camera/CaptureWorker.h"

#include <QDeadlineTimer>

namespace snapid::widgets {

namespace {
// The window of the measured frame rate.
constexpr qint64 kRateWindow_ms = 1000;
// The destructor waits this long for the worker (a file or a camera stops within a frame).
constexpr int kShutdownWait_ms = 2000;
} // namespace

CameraSource::CameraSource(QObject* parent) : QObject(parent) {}

CameraSource::~CameraSource() {
    if (!_worker) return;
    CaptureWorker* worker = _worker;
    disconnect(worker, nullptr, this, nullptr);
    worker->requestStop();
    if (worker->wait(QDeadlineTimer(kShutdownWait_ms))) delete worker;
    // else: it deletes itself (deleteLater on finished) if an event loop still runs.
}

void CameraSource::open(const CameraSourceSpec& source) {
    detachWorker();
    _source = source;
    _error.clear();
    _latest = QImage();
    _latestNumber = -1;
    _frameSize = QSize();
    _nominalRate_hz = 0.0;
    _delivered = 0;
    _droppedBefore = 0;
    _recentFrames.clear();
    _clock.start();
    if (!source.isValid()) {
        _error = tr("no camera source given: enter a device index, a stream URL or a video file");
        setState(State::Failed);
        emit errorOccurred(_error);
        return;
    }

    const int generation = ++_generation;
    auto* worker = new CaptureWorker(source, _endOfFile == EndOfFile::Loop);
    _worker = worker;
    connect(worker, &QThread::finished, worker, &QObject::deleteLater);
    connect(worker, &CaptureWorker::opened, this, [this, generation](QSize size, double rate_hz) {
        if (generation != _generation) return;
        _frameSize = size;
        _nominalRate_hz = rate_hz;
        setState(State::Playing);
        emit opened(size, rate_hz);
    });
    connect(worker, &CaptureWorker::frameReady, this, [this, generation] { takeFrame(generation); });
    connect(worker, &CaptureWorker::endOfStream, this, [this, generation] {
        if (generation != _generation) return;
        takeFrame(generation); // the very last frame, if it is still waiting
        detachWorker();
        setState(State::Ended);
        emit endOfStream();
    });
    connect(worker, &CaptureWorker::failed, this, [this, generation](const QString& message) {
        if (generation != _generation) return;
        detachWorker();
        _error = message;
        setState(State::Failed);
        emit errorOccurred(message);
    });
    setState(State::Opening);
    worker->start();
}

void CameraSource::close() {
    detachWorker();
    setState(State::Closed);
}

void CameraSource::detachWorker() {
    ++_generation;
    if (!_worker) return;
    _droppedBefore += _worker->droppedFrames();
    disconnect(_worker, nullptr, this, nullptr);
    _worker->requestStop(); // it finishes on its own and deletes itself
    _worker = nullptr;
}

void CameraSource::takeFrame(int generation) {
    if (generation != _generation || !_worker) return;
    qint64 number = -1;
    QImage frame = _worker->takeLatestFrame(&number);
    if (frame.isNull() || number == _latestNumber) return;
    _latest = std::move(frame);
    _latestNumber = number;
    ++_delivered;
    const qint64 now_ms = _clock.elapsed();
    _recentFrames.emplace_back(now_ms, number);
    while (_recentFrames.size() > 2 && _recentFrames.front().first < now_ms - kRateWindow_ms)
        _recentFrames.pop_front();
    emit frameArrived(_latest);
}

double CameraSource::measuredFrameRate_hz() const {
    if (_recentFrames.size() < 2) return 0.0;
    const auto& [first_ms, firstNumber] = _recentFrames.front();
    const auto& [last_ms, lastNumber] = _recentFrames.back();
    if (last_ms <= first_ms) return 0.0;
    return double(lastNumber - firstNumber) * 1000.0 / double(last_ms - first_ms);
}

qint64 CameraSource::droppedFrames() const {
    return _droppedBefore + (_worker ? _worker->droppedFrames() : 0);
}

void CameraSource::setEndOfFile(EndOfFile behaviour) {
    _endOfFile = behaviour;
    if (_worker) _worker->setLoopFiles(behaviour == EndOfFile::Loop);
}

void CameraSource::setState(State state) {
    if (state == _state) return;
    _state = state;
    emit stateChanged(state);
}

} // namespace snapid::widgets
