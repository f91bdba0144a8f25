// SPDX-License-Identifier: Apache-2.0
// Wizard page 3: the campaign trial by trial. For each trial the target offset in the 3-D viewer,
// the move to the offset start pose and the insertion (automatic or started by the operator) on the
// cell's worker, the automatic stop, the suggested outcome confirmed by the operator with a note,
// the part reset, the snapshot stored as trials/<id>.jpg; Pause, Resume, Skip, Redo last, Abort;
// progress with ETA. The GUI thread never waits: trials run through CellSession::runJob, commits
// and other file work on a thread pool.
#pragma once

#include "cell/GuidedCampaign.h"

#include "workflows/collection/OperatorPartSupply.h"

#include <QElapsedTimer>
#include <QFuture>
#include <QFutureWatcher>
#include <QString>
#include <QWizardPage>

#include <functional>
#include <memory>
#include <optional>

class QCheckBox;
class QGroupBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QVBoxLayout;

namespace snapid::studio {

class CollectionWizard;
class OffsetPlaneWidget;

class CollectionRunPage : public QWizardPage {
    Q_OBJECT
public:
    enum class State {
        Idle,              ///< between trials
        WaitingForReset,   ///< the operator resets the part (virtual cell with automatic reset off)
        WaitingToStart,    ///< the operator starts the insertion (automatic insertion off)
        Running,           ///< a trial runs on the cell
        WaitingForOutcome, ///< the operator confirms the suggested outcome
        Busy,              ///< a commit, skip or redo is written
        Paused,
        Finished,          ///< every trial recorded or skipped
        Aborted,
    };
    Q_ENUM(State)

    explicit CollectionRunPage(CollectionWizard& wizard);

    State state() const { return _state; }
    QString statusText() const;

    void initializePage() override;
    bool isComplete() const override;

public slots:
    void setPaused(bool paused);
    void skip();
    void redoLast();
    void abort();
    void confirmOutcome();
    void startInsertion();
    void partIsReset();

signals:
    void stateChanged(snapid::studio::CollectionRunPage::State state);

private:
    // The page's sections, built once by the constructor.
    void registerUnsavedWork();
    /// Progress, ETA, the target trial, the start pose and the status, one under the other.
    void buildProgressLabels(QVBoxLayout* column);
    QHBoxLayout* buildInsertOptions();
    QGroupBox* buildOperatorPrompt();
    QGroupBox* buildOutcomeBox();
    QHBoxLayout* buildControls();
    void connectControls();
    void connectFileWork();

    void setState(State state, const QString& status = {});
    void advance();
    void runTrial(const snapid::cell::PlannedTrial& trial);
    void onJobFinished(const QString& name, bool stopped, const QString& error);
    void showOutcome();
    /// Writes the trial awaiting its outcome with the selected one; `closing` (not empty) is added
    /// to its note: why it was written without the Confirm button.
    void commitOutcome(const QString& closing, std::function<void()> then);
    /// The window closes: the trial awaiting its outcome is written, then `done`.
    void recordBeforeClose(const QString& reason, std::function<void()> done);
    /// Runs `work` (file writes) off the GUI thread, then `then` on it; errors pause the campaign.
    void runFileWork(std::function<void()> work, std::function<void()> then);
    void showTarget(const std::optional<snapid::cell::PlannedTrial>& trial);
    void updateProgress();
    void updateButtons();
    void onQuestion(OperatorPartSupply::Question question, const QString& text);
    void onQuestionClosed();
    bool isVirtualCell() const;

    CollectionWizard& _wizard;
    State _state = State::Idle;
    QString _status;
    bool _paused = false;
    bool _skipAfterStop = false;
    bool _abortAfterStop = false;
    bool _resetConfirmed = false; ///< the operator reset the part for the next trial
    bool _connected = false;

    std::optional<snapid::cell::PlannedTrial> _current;
    std::shared_ptr<std::optional<snapid::cell::RecordedTrial>> _recorded;
    std::optional<bool> _suggested;
    QFuture<std::string> _snapshotJpeg; ///< the trial's snapshot, encoded off the GUI thread

    QElapsedTimer _runClock;      ///< since this run's first trial started
    int _trialsThisRun = 0;
    QFutureWatcher<QString> _fileWork;
    std::function<void()> _afterFileWork;

    QLabel* _progressText = nullptr;
    QProgressBar* _progress = nullptr;
    QLabel* _eta = nullptr;
    QLabel* _statusLabel = nullptr;
    QLabel* _target = nullptr;
    QLabel* _startPose = nullptr;
    QCheckBox* _autoInsert = nullptr;
    QCheckBox* _autoReset = nullptr;
    QPushButton* _start = nullptr;
    QGroupBox* _prompt = nullptr;
    QLabel* _promptText = nullptr;
    QPushButton* _promptYes = nullptr;
    QPushButton* _promptNo = nullptr;
    QGroupBox* _outcome = nullptr;
    QLabel* _suggestion = nullptr;
    QRadioButton* _success = nullptr;
    QRadioButton* _failure = nullptr;
    QLineEdit* _note = nullptr;
    QPushButton* _confirm = nullptr;
    QPushButton* _pause = nullptr;
    QPushButton* _skip = nullptr;
    QPushButton* _redo = nullptr;
    QPushButton* _abort = nullptr;
    OffsetPlaneWidget* _plane = nullptr;
};

} // namespace snapid::studio
