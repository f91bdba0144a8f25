// SPDX-License-Identifier: Apache-2.0
#include "CellSession.h"
#include "CoreMessageText.h"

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
// A UR3's status copy older than this (no samples: the sensor stream stopped) is read again.
constexpr qint64 kStatusMaxAge_ms = 500;

snapid::cell::VirtualCellOptions pacedOptions() {
    snapid::cell::VirtualCellOptions options;
    options.pacing = snapid::cell::Pacing::RealTime; // a person watches: motions take real time
    return options;
}
} // namespace

CellSession::CellSession(QObject* parent) : QObject(parent) {
    qRegisterMetaType<snapid::studio::TrialRunResult>();
    _thread.setObjectName(QStringLiteral("snapid-cell"));
    _worker = new QObject;
    _worker->moveToThread(&_thread);
    connect(&_thread, &QThread::finished, _worker, &QObject::deleteLater);
    _thread.start();
    openVirtualCell(snapid::cell::CellDescription{});
}

CellSession::~CellSession() {
    stop();
    closeCell();
    _thread.quit();
    _thread.wait();
    // A connection that finished after the window went: its devices' threads end here.
    std::lock_guard<std::mutex> lock(_mutex);
    _incoming.reset();
}

void CellSession::openVirtualCell(const snapid::cell::CellDescription& description) {
    snapid::cell::VirtualCellSettings settings;
    settings.layout = snapid::cell::cellLayoutFor(description);
    snapid::cell::VirtualCellOptions options = pacedOptions();
    options.safety = description.safety;
    _cell = std::make_unique<snapid::cell::VirtualCell>(description.part, settings, options);
    _kind = Kind::Virtual;
    _description = description;
    // The GUI thread never takes the cell's lock (a busy worker could hold it for long): the
    // worker, already holding it when a sample arrives, copies what the views need.
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _latest = captureState(_cell->world());
        _pending.clear();
        _pendingPhases.clear();
    }
    _sensor = &_cell->sensor();
    _subscription = _sensor->subscribe([this](const snapid::protocol::SensorSample& sample) {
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
}

void CellSession::closeCell() {
    if (_sensor) _sensor->unsubscribe(_subscription);
    _sensor = nullptr;
    if (_connection) {
        // Made on the worker thread, where its drivers' objects live: destroyed there too.
        QMetaObject::invokeMethod(_worker, [this] { _connection.reset(); }, Qt::BlockingQueuedConnection);
    }
    _cell.reset();
}

bool CellSession::openCell(const snapid::cell::CellDescription& description) {
    if (_busy || _connecting) return false;
    closeCell();
    _lastError.clear();
    if (description.kind == snapid::cell::CellKind::Virtual) {
        openVirtualCell(description);
        emit cellOpened();
        return true;
    }
    // Until connected the session shows the described cell with nothing answering.
    _kind = Kind::Ur3;
    _description = description;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _latest = CellSnapshot{};
        _pending.clear();
        _pendingPhases.clear();
    }
    _connecting = true;
    emit connectingChanged(true);
    QMetaObject::invokeMethod(_worker, [this, description] {
        QString error;
        std::unique_ptr<snapid::cell::CellConnection> connection;
        try {
            // The emulator supplies its own parts; a real cell asks the operator, when the
            // Studio set a part supply, and otherwise fails a trial with the reason.
            snapid::cell::CellConnectOptions options;
            options.askForNewPart = _askForNewPart;
            options.askPartSeated = _askPartSeated;
            connection = snapid::cell::connectCell(description, options);
        } catch (const std::exception& e) {
            error = coreMessageText(e);
        }
        {
            std::lock_guard<std::mutex> lock(_mutex);
            _incoming = std::move(connection);
        }
        QMetaObject::invokeMethod(this, [this, error] { connected(error); }, Qt::QueuedConnection);
    }, Qt::QueuedConnection);
    return true;
}

void CellSession::connected(const QString& error) {
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _connection = std::move(_incoming);
    }
    _connecting = false;
    emit connectingChanged(false);
    if (!_connection) {
        _lastError = error;
        emit cellFailed(error);
        return;
    }
    // Samples arrive on the sensor driver's I/O thread. The arm's state and the controller's status
    // are copied there too (every few samples), so the GUI thread never calls into the drivers nor
    // waits for their locks: takeSnapshot() and the status getters read these copies.
    refreshUr3Status();
    _sensor = &_connection->devices().sensor;
    _subscription = _sensor->subscribe([this](const snapid::protocol::SensorSample& sample) {
        const bool capture = ++_samplesSinceCapture >= kSamplesPerCapture;
        std::optional<Ur3Capture> arm;
        if (capture) {
            _samplesSinceCapture = 0;
            arm = captureUr3();
        }
        std::lock_guard<std::mutex> lock(_mutex);
        if (_pending.size() >= kMaxPendingSamples) _pending.erase(_pending.begin(), _pending.begin() + 1000);
        _pending.push_back(sample);
        _latest.wrench = sample.wrench;
        if (arm) storeUr3(*arm);
    });
    emit cellOpened();
}

CellSession::Ur3Capture CellSession::captureUr3() const {
    Ur3Capture c;
    c.status = _connection->status();
    try {
        c.jointAngles_rad = _connection->safeArm().jointAngles();
        c.tcp = _connection->safeArm().tcpPose();
    } catch (const std::exception&) {
        // No robot state yet (or any more): the last known pose stays.
    }
    c.at_ms = QDateTime::currentMSecsSinceEpoch();
    return c;
}

void CellSession::storeUr3(const Ur3Capture& c) {
    if (c.jointAngles_rad) _latest.jointAngles_rad = *c.jointAngles_rad;
    if (c.tcp) _latest.tcp = *c.tcp;
    _ur3Status = c.status;
    _ur3StatusAt_ms = c.at_ms;
}

void CellSession::refreshUr3Status() const {
    if (!_connection) return;
    const Ur3Capture c = captureUr3();
    std::lock_guard<std::mutex> lock(_mutex);
    _ur3Status = c.status;
    _ur3StatusAt_ms = c.at_ms;
}

snapid::cell::CellConnectionStatus CellSession::ur3Status() const {
    bool stale = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        stale = QDateTime::currentMSecsSinceEpoch() - _ur3StatusAt_ms > kStatusMaxAge_ms;
    }
    // The copy comes with the sensor's samples; without them (the stream stopped) read it here,
    // a short lock in the driver, at most every kStatusMaxAge_ms.
    if (stale) refreshUr3Status();
    std::lock_guard<std::mutex> lock(_mutex);
    return _ur3Status;
}

snapid::cell::CellDevices CellSession::devices() {
    snapid::cell::CellDevices d = _kind == Kind::Virtual ? _cell->devices() : _connection->devices();
    // The live plot marks each phase as it begins: the start goes out with the next snapshot.
    d.phaseStarted = [this](snapid::Phase phase, double start_s) {
        std::lock_guard<std::mutex> lock(_mutex);
        _pendingPhases.push_back({phase, start_s});
    };
    return d;
}

snapid::cell::SafeRobotArm& CellSession::safeArm() const {
    return _kind == Kind::Virtual ? _cell->safeArm() : _connection->safeArm();
}

QString CellSession::robotName() const {
    if (_kind == Kind::Virtual) return tr("virtual UR3");
    if (_connection) return QString::fromStdString(ur3Status().robot);
    return QString::fromStdString(_description.robot.host);
}

bool CellSession::robotConnected() const {
    if (_kind == Kind::Virtual) return true;
    return _connection && ur3Status().connected;
}

bool CellSession::sensorConnected() const {
    if (_kind == Kind::Virtual) return true;
    return _connection && _sensorRate_Hz > 0.0;
}

QString CellSession::robotMode() const {
    QString mode = !_busy ? tr("idle") : _stopping ? tr("stopping") : tr("moving");
    if (_kind == Kind::Ur3 && _connection) {
        const auto s = ur3Status();
        if (!s.robotMode.empty()) mode += QStringLiteral(" (%1)").arg(QString::fromStdString(s.robotMode));
    }
    return mode;
}

bool CellSession::needsUser() const { return hasArm() && safeArm().needsUser(); }

QString CellSession::safetyMode() const {
    if (!hasArm()) return tr("not connected");
    QString mode = tr("normal");
    if (const auto stop = safeArm().safetyStop()) mode = tr("stopped: %1").arg(coreMessageText(stop->reason));
    if (_kind == Kind::Ur3) {
        const auto s = ur3Status();
        if (!s.safetyMode.empty()) mode += QStringLiteral(" (%1)").arg(QString::fromStdString(s.safetyMode));
    }
    return mode;
}

const snapid::cell::SafetyLimits& CellSession::safetyLimits() const {
    return hasArm() ? safeArm().envelope().limits() : _description.safety;
}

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
        snapshot.phaseStarts.swap(_pendingPhases);
    }
    snapshot.busy = _busy;

    // The rate the samples arrive at on the wall clock, smoothed over a few snapshots.
    const qint64 now_ms = QDateTime::currentMSecsSinceEpoch();
    if (_lastSnapshot_ms >= 0 && now_ms > _lastSnapshot_ms) {
        const double rate = 1000.0 * static_cast<double>(snapshot.samples.size()) /
                            static_cast<double>(now_ms - _lastSnapshot_ms);
        // The virtual cell's sensor only runs with the arm; a real one streams all the time.
        _sensorRate_Hz = snapshot.busy || _kind == Kind::Ur3 ? 0.8 * _sensorRate_Hz + 0.2 * rate : 0.0;
    }
    _lastSnapshot_ms = now_ms;
    return snapshot;
}

bool CellSession::runTrial(const QString& id, const snapid::cell::PoseOffset& offset, quint64 seed) {
    bool expected = false;
    if (!hasArm() || _connecting) return false;
    if (!_busy.compare_exchange_strong(expected, true)) return false;
    _cancel = false;
    safeArm().clearPendingStop(); // a Stop of an earlier run must not end this one's first move
    _stopping = false;
    {
        std::lock_guard<std::mutex> lock(_mutex);
        _latest.offset = offset;
    }
    emit busyChanged(true);
    emit motionStarted(QStringLiteral("trial"));
    emit trialStarted(id);
    QMetaObject::invokeMethod(_worker, [this, id, offset, seed] {
        TrialRunResult result;
        result.id = id;
        result.offset = offset;
        try {
            result.trial = snapid::cell::runTrial(devices(), id.toStdString(), offset, seed, {}, &_cancel);
            result.end = TrialRunResult::End::Completed;
        } catch (const snapid::Cancelled&) {
            result.end = TrialRunResult::End::Stopped;
            result.message = tr("stopped by the user");
        } catch (const std::exception& e) {
            // After a Stop the next motion is refused by the latch: still the user's stop.
            result.end = _cancel ? TrialRunResult::End::Stopped : TrialRunResult::End::Failed;
            result.message = coreMessageText(e);
        }
        QMetaObject::invokeMethod(this, [this, result] { finish(result); }, Qt::QueuedConnection);
    }, Qt::QueuedConnection);
    return true;
}

bool CellSession::runJob(const QString& name, CellJob job, bool movesArm) {
    bool expected = false;
    if (!hasArm() || _connecting || !job) return false;
    if (!_busy.compare_exchange_strong(expected, true)) return false;
    _cancel = false;
    safeArm().clearPendingStop(); // a Stop of an earlier run must not end this one's first move
    _stopping = false;
    emit busyChanged(true);
    if (movesArm) emit motionStarted(name);
    QMetaObject::invokeMethod(_worker, [this, name, job = std::move(job)] {
        bool stopped = false;
        QString error;
        try {
            job(devices(), _cancel);
        } catch (const snapid::Cancelled&) {
            stopped = true;
        } catch (const std::exception& e) {
            error = coreMessageText(e);
        }
        if (!stopped && _cancel) stopped = true; // stopped between the job's motions
        QMetaObject::invokeMethod(this, [this, name, stopped, error] {
            _busy = false;
            _stopping = false;
            emit jobFinished(name, stopped, error);
            emit busyChanged(false);
        }, Qt::QueuedConnection);
    }, Qt::QueuedConnection);
    return true;
}

void CellSession::setDisplayedOffset(const snapid::cell::PoseOffset& offset) {
    std::lock_guard<std::mutex> lock(_mutex);
    _latest.offset = offset;
}

void CellSession::setOperatorPartSupply(std::function<void(std::uint64_t)> askForNewPart,
                                        std::function<bool()> askPartSeated) {
    _askForNewPart = std::move(askForNewPart);
    _askPartSeated = std::move(askPartSeated);
}

void CellSession::finish(TrialRunResult result) {
    _busy = false;
    _stopping = false;
    emit trialFinished(result);
    emit busyChanged(false);
}

void CellSession::stop() { stopFor(kStopReason); }

void CellSession::stopFor(const std::string& reason) {
    const bool busy = _busy;
    endJob();
    // Latched after the stop, so the motion under way ends as stopped (not as a fault) and any
    // motion after it is refused until the user acknowledges.
    if (!busy || !hasArm()) return;
    if (!safeArm().needsUser()) _stopReason = reason;
    safeArm().reportFault(snapid::cell::SafetyStopCause::Reported, reason);
}

void CellSession::endJob() {
    if (!_busy) return; // nothing runs: nothing to end (and no stop left for the next job)
    _stopping = true;
    _cancel = true;                 // between motions: the procedure checks it
    if (hasArm()) safeArm().stop(); // during a motion: decelerates to rest, MoveEnd::Stopped
}

bool CellSession::acknowledgeSafetyStop() {
    if (!hasArm() || _busy) return false;
    safeArm().acknowledge();
    return true;
}

std::optional<snapid::cell::SafetyStopReport> CellSession::safetyStop() const {
    return hasArm() ? safeArm().safetyStop() : std::nullopt;
}

bool CellSession::isStudioStop(const snapid::cell::SafetyStopReport& stop) const {
    return stop.cause == snapid::cell::SafetyStopCause::Reported && stop.reason.find(_stopReason) != std::string::npos;
}

QString CellSession::sensorName() const {
    if (_kind == Kind::Virtual) return tr("the virtual FT300");
    const auto& sensor = _description.sensor;
    if (sensor.link == snapid::cell::SensorLink::Urcap)
        return tr("FT300 (URCap stream %1:%2)")
            .arg(QString::fromStdString(sensor.host.empty() ? _description.robot.host : sensor.host))
            .arg(sensor.port);
    return tr("FT300 (serial %1)").arg(QString::fromStdString(sensor.serialPort));
}

} // namespace snapid::studio
