#include "CellSession.h"

#include "cell/VirtualCell.h"
#include "method/Error.h"

#include <QDateTime>
#include <QLoggingCategory>

namespace snapid::studio {

Q_LOGGING_CATEGORY(lcCell, "snapid.studio.cell")

namespace {
// The samples a snapshot may hold if the GUI falls behind (10 s at 1 kHz): older ones are dropped.
constexpr std::size_t kMaxPendingSamples = 10000;
// The arm and contact state is copied every this many samples (100 Hz / 3: the views' ~30 Hz).
constexpr int kSamplesPerCapture = 3;

snapid::cell::VirtualCellOptions pacedOptions() {
    snapid::cell::VirtualCellOptions options;
    options.pacing = snapid::cell::Pacing::RealTime; // a person watches: motions take real time
    return options;
}
} // namespace

CellSession::CellSession(QObject* parent) : QObject(parent) {
    qRegisterMetaType<snapid::studio::TrialRunResult>();
    _cell = std::make_unique<snapid::cell::VirtualCell>(snapid::cell::PartDescription::fourHookBox(),
                                                        snapid::cell::VirtualCellSettings{}, pacedOptions());
    // The GUI thread never takes the cell's lock (a busy worker could hold it for long): the
    // worker, already holding it when a sample arrives, copies what the views need.
    _latest = captureState(_cell->world());
    _subscription = _cell->sensor().subscribe([this](const snapid::cell::SensorSample& sample) {
        const bool capture = ++_samplesSinceCapture >= kSamplesPerCapture;
        CellSnapshot state;
        if (capture) {
            _samplesSinceCapture = 0;
            state = captureState(_cell->world());
        }
        std::lock_guard<std::mutex> lock(_mutex);
        if (_pending.size() >= kMaxPendingSamples) _pending.erase(_pending.begin(), _pending.begin() + 1000);
        _pending.push_back(sample);
        if (capture) {
            state.offset = _latest.offset;
            _latest = std::move(state);
        }
        _latest.wrench = sample.wrench;
    });
    _thread.setObjectName(QStringLiteral("snapid-cell"));
    _worker = new QObject;
    _worker->moveToThread(&_thread);
    connect(&_thread, &QThread::finished, _worker, &QObject::deleteLater);
    _thread.start();
}

CellSession::~CellSession() {
    stop();
    _thread.quit();
    _thread.wait();
    _cell->sensor().unsubscribe(_subscription);
}

QString CellSession::robotMode() const {
    if (!_busy) return tr("idle");
    return _stopping ? tr("stopping") : tr("moving");
}

bool CellSession::needsUser() const { return _cell->safeArm().needsUser(); }

QString CellSession::safetyMode() const {
    if (const auto stop = _cell->safeArm().safetyStop())
        return tr("stopped: %1").arg(QString::fromStdString(stop->reason));
    return tr("normal");
}

const snapid::cell::SafetyLimits& CellSession::safetyLimits() const { return _cell->safeArm().envelope().limits(); }

CellSnapshot CellSession::captureState(const snapid::cell::VirtualCellWorld& world) {
    CellSnapshot state;
    state.jointAngles_rad = world.jointAngles();
    state.tcp = world.tcpPose();
    state.wrench = world.lastSample().wrench;
    state.hookStates = world.hookStates();
    return state;
}

CellSnapshot CellSession::takeSnapshot() {
    CellSnapshot snapshot;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        snapshot.jointAngles_rad = _latest.jointAngles_rad;
        snapshot.tcp = _latest.tcp;
        snapshot.wrench = _latest.wrench;
        snapshot.hookStates = _latest.hookStates;
        snapshot.offset = _latest.offset;
        snapshot.samples.swap(_pending);
    }
    snapshot.busy = _busy;

    // The rate the samples arrive at on the wall clock, smoothed over a few snapshots.
    const qint64 now_ms = QDateTime::currentMSecsSinceEpoch();
    if (_lastSnapshot_ms >= 0 && now_ms > _lastSnapshot_ms) {
        const double rate = 1000.0 * static_cast<double>(snapshot.samples.size()) /
                            static_cast<double>(now_ms - _lastSnapshot_ms);
        _sensorRate_Hz = snapshot.busy ? 0.8 * _sensorRate_Hz + 0.2 * rate : 0.0;
    }
    _lastSnapshot_ms = now_ms;
    return snapshot;
}

bool CellSession::runTrial(const QString& id, const snapid::cell::PoseOffset& offset, quint64 seed) {
    bool expected = false;
    if (!_busy.compare_exchange_strong(expected, true)) return false;
    _cancel = false;
    _stopping = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _latest.offset = offset;
    }
    emit busyChanged(true);
    emit trialStarted(id);
    QMetaObject::invokeMethod(_worker, [this, id, offset, seed] {
        TrialRunResult result;
        result.id = id;
        result.offset = offset;
        try {
            result.trial = snapid::cell::runTrial(_cell->devices(), id.toStdString(), offset, seed, {}, &_cancel);
            result.end = TrialRunResult::End::Completed;
        } catch (const snapid::Cancelled&) {
            result.end = TrialRunResult::End::Stopped;
            result.message = tr("stopped by the user");
        } catch (const std::exception& e) {
            result.end = TrialRunResult::End::Failed;
            result.message = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(this, [this, result] { finish(result); }, Qt::QueuedConnection);
    }, Qt::QueuedConnection);
    return true;
}

void CellSession::finish(TrialRunResult result) {
    _busy = false;
    _stopping = false;
    emit trialFinished(result);
    emit busyChanged(false);
}

void CellSession::stop() {
    if (_busy) _stopping = true;
    _cancel = true;            // between motions: the procedure checks it
    _cell->safeArm().stop();   // during a motion: decelerates to rest, MoveEnd::Stopped
}

void CellSession::acknowledgeSafetyStop() { _cell->safeArm().acknowledge(); }

} // namespace snapid::studio
