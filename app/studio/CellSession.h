// SPDX-License-Identifier: Apache-2.0
// The cell the Studio talks to, on its own worker thread: the virtual cell (paced to the wall
// clock, the default) or a described UR3 cell (real or emulated) connected through connectCell.
// The GUI thread only takes snapshots and queues work.
#pragma once

#include "cell/CellTrial.h"
#include "cell/SafeRobotArm.h"
#include "cell/SafetyLimits.h"
#include "protocol/SensorSample.h"
#include "cell/SnapFitContact.h"
#include "cell/TaskFrame.h"
#include "cellconfig/CellConnection.h"
#include "cellconfig/CellDescription.h"

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace snapid::cell {
class VirtualCell;
class VirtualCellWorld;
}

namespace snapid::studio {

/// A recorded phase of the running trial began (CellDevices::phaseStarted).
struct LivePhaseStart {
    snapid::Phase phase = snapid::Phase::Assembly;
    double sensorTime_s = 0.0; ///< on the sensor's clock, as the samples' t_s
};

/// What the views show of the cell at one instant (taken on the GUI thread, ~30 Hz).
struct CellSnapshot {
    std::array<double, 6> jointAngles_rad{};
    snapid::cell::TaskPose tcp;
    snapid::cell::PoseOffset offset;                  ///< the offset of the running (or last) trial
    std::array<double, 6> wrench{};                   ///< the last sample: Fx Fy Fz (N) Tx Ty Tz (N m)
    std::vector<snapid::protocol::SensorSample> samples;  ///< every sample since the previous snapshot
    std::vector<LivePhaseStart> phaseStarts;          ///< the phases begun since the previous snapshot
    std::vector<snapid::cell::HookContactState> hookStates; ///< the virtual cell's contact per hook
    bool busy = false;                                ///< a trial is running
};

/// How a trial run by the session ended.
struct TrialRunResult {
    enum class End { Completed, Stopped, Failed };
    End end = End::Completed;
    QString id;
    snapid::cell::PoseOffset offset;
    QString message;                                  ///< why it stopped or failed, for the user
    std::optional<snapid::cell::RecordedTrial> trial; ///< the recorded trial when Completed
};

/// Owns the open cell (the virtual cell or a connection to a described cell) and the thread its
/// blocking calls run on: connecting, motions. stop() wins over everything: it cancels the running
/// procedure, stops the arm's motion and latches a safety stop the user acknowledges.
class CellSession : public QObject {
    Q_OBJECT
public:
    /// Virtual: the in-process virtual cell; Ur3: a UR3 with its FT300 (real or the emulator).
    enum class Kind { Virtual, Ur3 };

    explicit CellSession(QObject* parent = nullptr);
    ~CellSession() override;

    Kind kind() const { return _kind; }
    /// The description of the open (or opening) cell.
    const snapid::cell::CellDescription& description() const { return _description; }
    /// Opens the cell: the virtual cell at once, a UR3 cell on the worker thread (seconds);
    /// connectingChanged, then cellOpened or cellFailed follow. False while a trial runs or
    /// another cell is connecting. The previous cell is closed first.
    bool openCell(const snapid::cell::CellDescription& description);
    bool isConnecting() const { return _connecting.load(); }
    /// The last connection error (one line), empty after a successful open.
    QString lastError() const { return _lastError; }
    /// "virtual UR3" or the robot's model, host and whether it is the emulator.
    QString robotName() const;
    /// True when the robot and the sensor answer (the virtual cell always does).
    bool robotConnected() const;
    bool sensorConnected() const;
    bool isBusy() const { return _busy.load(); }
    /// "idle", "moving" (a trial runs) or "stopping", with the controller's robot mode on a UR3.
    QString robotMode() const;
    /// "normal" or "stopped: REASON" while the safe arm is latched.
    QString safetyMode() const;
    bool needsUser() const;
    /// The latched safety stop, if any (the user's Stop, an abort, a stalled sensor, a fault).
    std::optional<snapid::cell::SafetyStopReport> safetyStop() const;
    /// True when `stop` is the latch of this session's Stop (stop() or stopFor()).
    bool isStudioStop(const snapid::cell::SafetyStopReport& stop) const;
    /// The cell's force sensor for the user: "the virtual FT300", "FT300 (URCap stream HOST:PORT)",
    /// "FT300 (serial PORT)".
    QString sensorName() const;
    const snapid::cell::SafetyLimits& safetyLimits() const;
    /// Samples per second over the last snapshots (0 while the cell is idle).
    double sensorRate_Hz() const { return _sensorRate_Hz; }

    /// GUI thread: the state now and the samples since the previous call.
    CellSnapshot takeSnapshot();

    /// Runs one trial of the paper's procedure at `offset` on the worker thread; ignored (returns
    /// false) while another runs. trialStarted, then trialFinished follow on the GUI thread.
    bool runTrial(const QString& id, const snapid::cell::PoseOffset& offset, quint64 seed);

    /// A workflow's work on the cell (a campaign step, a recovery run): runs on the worker thread
    /// with the cell's devices (the arm behind the safety envelope) and the session's cancel flag,
    /// set by stop() and endJob(). It may throw: snapid::Cancelled ends it as stopped, anything else
    /// as failed (and stopped too when the cancel flag is set).
    using CellJob = std::function<void(const snapid::cell::CellDevices& devices, const std::atomic<bool>& cancel)>;
    /// Queues `job` on the worker thread; false (and nothing runs) while the cell is busy,
    /// connecting or has no arm. busyChanged(true) now; jobFinished then busyChanged(false) follow
    /// on the GUI thread. Report progress from inside the job with queued calls to GUI objects.
    /// `movesArm` false: the job only reads or zeroes (no motionStarted).
    bool runJob(const QString& name, CellJob job, bool movesArm = true);
    /// The offset the views show as the running trial's (any thread).
    void setDisplayedOffset(const snapid::cell::PoseOffset& offset);

    /// The part supply of a real cell (CellConnectOptions::askForNewPart / askPartSeated): called on
    /// the worker thread; set before openCell(). Unset: a real cell's resetPart fails with the reason.
    void setOperatorPartSupply(std::function<void(std::uint64_t trialSeed)> askForNewPart,
                               std::function<bool()> askPartSeated);

    /// The user's acknowledgement of a latched safety stop (only on an explicit user action). False
    /// (nothing cleared) while a job or trial is still running down.
    bool acknowledgeSafetyStop();

    /// For workflows and tests: the virtual cell (only while kind() is Virtual; its motions belong
    /// to the worker thread).
    snapid::cell::VirtualCell& virtualCell() { return *_cell; }

    /// The reason the Studio's Stop latches with (SafeRobotArm::reportFault).
    static constexpr const char* kStopReason = "Stop pressed in the Studio";
    /// stop() with another reason ("the Studio was closed during a motion").
    void stopFor(const std::string& reason);

public slots:
    /// The Stop: cancels the running trial or job, stops the arm's motion (MoveEnd::Stopped) and,
    /// when one runs, latches the safe arm (SafetyStopCause::Reported), so that a Stop that comes
    /// between two motions is not lost: the next motion is refused until the user acknowledges.
    /// Any thread.
    void stop();
    /// Ends the running trial or job without a latch (a workflow's Skip or Abort): cancels it and
    /// stops the arm's motion.
    void endJob();

signals:
    void trialStarted(const QString& id);
    void trialFinished(const snapid::studio::TrialRunResult& result);
    /// A runJob() job ended: `error` is empty when it completed; `stopped` when it was cancelled.
    void jobFinished(const QString& name, bool stopped, const QString& error);
    void busyChanged(bool busy);
    /// A trial or a job that moves the arm was started (`name`: the job's, or "trial"): a plan made
    /// from the arm's pose before it no longer starts where the arm is.
    void motionStarted(const QString& name);
    void connectingChanged(bool connecting);
    void cellOpened();
    /// One line for the user: which device failed and why.
    void cellFailed(const QString& error);

private:
    void finish(TrialRunResult result);
    void closeCell();
    void openVirtualCell(const snapid::cell::CellDescription& description);
    void connected(const QString& error);
    snapid::cell::CellDevices devices();
    snapid::cell::SafeRobotArm& safeArm() const;
    bool hasArm() const { return _kind == Kind::Virtual ? _cell != nullptr : _connection != nullptr; }

    std::function<void(std::uint64_t)> _askForNewPart;
    std::function<bool()> _askPartSeated;
    Kind _kind = Kind::Virtual;
    snapid::cell::CellDescription _description;
    std::unique_ptr<snapid::cell::VirtualCell> _cell;            // Kind::Virtual
    std::unique_ptr<snapid::cell::CellConnection> _connection;   // Kind::Ur3; made and destroyed on the worker
    std::unique_ptr<snapid::cell::CellConnection> _incoming;     // handed from the worker, under _mutex
    snapid::cell::ForceSensor* _sensor = nullptr;                // the subscribed sensor
    std::atomic<bool> _connecting{false};
    QString _lastError;
    QThread _thread;
    QObject* _worker = nullptr; // lives on _thread: queued calls run there
    std::atomic<bool> _busy{false};
    std::atomic<bool> _cancel{false};
    std::atomic<bool> _stopping{false};
    std::string _stopReason = kStopReason; // the last stop's (GUI thread)

    static CellSnapshot captureState(const snapid::cell::VirtualCellWorld& world);

    /// A UR3's arm state and status as read on the sensor's thread (never on the GUI thread).
    struct Ur3Capture {
        snapid::cell::CellConnectionStatus status;
        std::optional<std::array<double, 6>> jointAngles_rad;
        std::optional<snapid::cell::TaskPose> tcp;
        qint64 at_ms = 0;
    };
    Ur3Capture captureUr3() const;
    void storeUr3(const Ur3Capture& capture); // under _mutex
    void refreshUr3Status() const;
    snapid::cell::CellConnectionStatus ur3Status() const;

    mutable std::mutex _mutex; // guards _pending, _pendingPhases, _latest and the UR3 status copy
    std::vector<snapid::protocol::SensorSample> _pending;
    std::vector<LivePhaseStart> _pendingPhases;
    CellSnapshot _latest;      // arm, contact and offset as last captured (no samples)
    mutable snapid::cell::CellConnectionStatus _ur3Status; // a UR3's status as last captured
    mutable qint64 _ur3StatusAt_ms = 0;
    int _samplesSinceCapture = 0; // the sample delivery thread only (the virtual cell's worker, a sensor driver's I/O)
    int _subscription = 0;

    double _sensorRate_Hz = 0.0;
    qint64 _lastSnapshot_ms = -1;
};

} // namespace snapid::studio

Q_DECLARE_METATYPE(snapid::studio::TrialRunResult)
