// SPDX-License-Identifier: Apache-2.0
#include "workflows/collection/CollectionRunPage.h"
#include "CoreMessageText.h"

#include "workflows/collection/CollectionPlanPage.h"
#include "workflows/collection/CollectionWizard.h"
#include "workflows/collection/DurationText.h"
#include "workflows/collection/OffsetPlaneWidget.h"
#include "workflows/collection/TaughtStartArm.h"

#include "CellSession.h"
#include "workflows/WorkflowContext.h"

#include "cell/CellFixture.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>
#include <QLoggingCategory>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>
#include <set>

namespace snapid::studio {

namespace {

const QString kTrialJob = QStringLiteral("collection: trial");

/// A real cell's fixture during a wizard trial: the part supply as it is (the operator's prompt),
/// but "is it seated?" is left to the Run page, where the operator confirms the outcome with the
/// force profile's suggestion in view (one question, not two).
class OutcomeConfirmedLater final : public snapid::cell::CellFixture {
public:
    explicit OutcomeConfirmedLater(snapid::cell::CellFixture& fixture) : _fixture(fixture) {}
    void resetPart(std::uint64_t trialSeed) override { _fixture.resetPart(trialSeed); }
    bool partSeated() const override { return false; }

private:
    snapid::cell::CellFixture& _fixture;
};

QString offsetText(const snapid::cell::PoseOffset& o) {
    return QObject::tr("dx %1 mm, dθz %2°").arg(o.dx_mm, 0, 'f', 2).arg(o.dtheta_z_deg, 0, 'f', 2);
}

} // namespace

CollectionRunPage::CollectionRunPage(CollectionWizard& wizard) : _wizard(wizard) {
    setObjectName(QStringLiteral("collectionRunPage"));
    registerUnsavedWork();
    setTitle(tr("Run"));
    setSubTitle(tr("Each trial: the move to its offset start pose, the insertion, the automatic stop, "
                   "then your confirmation of the outcome."));

    auto* left = new QVBoxLayout;
    buildProgressLabels(left);
    left->addLayout(buildInsertOptions());
    left->addWidget(buildOperatorPrompt());
    left->addWidget(buildOutcomeBox());
    left->addLayout(buildControls());
    left->addStretch(1);
    _plane = new OffsetPlaneWidget;
    _plane->setObjectName(QStringLiteral("runPlane"));
    auto* layout = new QHBoxLayout(this);
    layout->addLayout(left, 3);
    layout->addWidget(_plane, 2);

    connectControls();
    connectFileWork();
}

void CollectionRunPage::registerUnsavedWork() {
    // Closing the window while a trial awaits its outcome asks first and keeps the trial.
    _wizard.views().addUnsavedWork(
        this, {[this] {
                   if (_state != State::WaitingForOutcome || !_recorded || !*_recorded) return QString();
                   return tr("Trial %1 awaits the confirmation of its outcome").arg(QString::fromStdString((*_recorded)->trial.id));
               },
               [this](const QString& reason, std::function<void()> done) { recordBeforeClose(reason, std::move(done)); }});
}

void CollectionRunPage::connectControls() {
    connect(_start, &QPushButton::clicked, this, &CollectionRunPage::startInsertion);
    connect(_confirm, &QPushButton::clicked, this, &CollectionRunPage::confirmOutcome);
    connect(_pause, &QPushButton::toggled, this, &CollectionRunPage::setPaused);
    connect(_skip, &QPushButton::clicked, this, &CollectionRunPage::skip);
    connect(_redo, &QPushButton::clicked, this, &CollectionRunPage::redoLast);
    connect(_abort, &QPushButton::clicked, this, &CollectionRunPage::abort);
    auto remember = [this] {
        QSettings s;
        s.beginGroup(QLatin1String(kCollectionSettingsGroup));
        s.setValue(QStringLiteral("autoInsert"), _autoInsert->isChecked());
        s.setValue(QStringLiteral("autoReset"), _autoReset->isChecked());
        s.endGroup();
        if (_state == State::WaitingToStart || _state == State::WaitingForReset) {
            setState(State::Idle);
            advance();
        }
    };
    connect(_autoInsert, &QCheckBox::toggled, this, remember);
    connect(_autoReset, &QCheckBox::toggled, this, remember);
    connect(_promptYes, &QPushButton::clicked, this, [this] {
        if (_state == State::WaitingForReset) partIsReset();
        else _wizard.partSupply().answer(true);
    });
    connect(_promptNo, &QPushButton::clicked, this, [this] { _wizard.partSupply().answer(false); });
}

void CollectionRunPage::connectFileWork() {
    connect(&_fileWork, &QFutureWatcher<QString>::finished, this, [this] {
        const QString error = _fileWork.result();
        auto then = std::move(_afterFileWork);
        _afterFileWork = nullptr;
        if (!error.isEmpty()) {
            qCCritical(lcCollection).noquote() << (tr("Collection: %1").arg(error));
            _paused = true;
            _pause->setChecked(true);
            setState(State::Paused, tr("Could not write the campaign: %1").arg(error));
            return;
        }
        if (then) then();
    });
}

bool CollectionRunPage::isVirtualCell() const {
    return _wizard.context().cellSession().kind() == CellSession::Kind::Virtual;
}

void CollectionRunPage::initializePage() {
    if (!_connected) {
        _connected = true;
        CellSession& session = _wizard.context().cellSession();
        connect(&session, &CellSession::jobFinished, this, &CollectionRunPage::onJobFinished);
        OperatorPartSupply& supply = _wizard.partSupply();
        connect(&supply, &OperatorPartSupply::questionAsked, this, &CollectionRunPage::onQuestion);
        connect(&supply, &OperatorPartSupply::questionClosed, this, &CollectionRunPage::onQuestionClosed);
        connect(&_wizard, &CollectionWizard::stopPressed, this, [this] {
            // The window's Stop (Esc) stopped the cell: the campaign pauses.
            if (_state == State::Running) {
                _paused = true;
                _pause->setChecked(true);
            }
        });
    }
    QString error;
    if (!_wizard.campaign() && !_wizard.startCampaign(&error)) {
        setState(State::Aborted, tr("Cannot start the campaign: %1").arg(error));
        return;
    }
    _autoReset->setVisible(isVirtualCell());
    const StartPoseShift& shift = _wizard.startPoseShift();
    _startPose->setText(tr("Start pose: %1").arg(shift.isNominal() ? tr("nominal") : tr("taught, %1").arg(startPoseShiftText(shift))));
    qCInfo(lcCollection).noquote() << (
        tr("Collection: campaign '%1' in %2").arg(_wizard.datasetName(), QString::fromStdString(_wizard.campaign()->folder().string())));
    setState(State::Idle);
    QTimer::singleShot(0, this, &CollectionRunPage::advance);
}

QString CollectionRunPage::statusText() const { return _status; }

void CollectionRunPage::setState(State state, const QString& status) {
    _state = state;
    if (!status.isEmpty() || state == State::Idle) _status = status;
    _statusLabel->setText(_status);
    const bool resetPrompt = state == State::WaitingForReset;
    if (resetPrompt) {
        _promptText->setText(tr("Pull the assembled part apart and put a new male part in the gripper, then press Done."));
        _promptYes->setText(tr("Done"));
        _promptNo->hide();
        _prompt->show();
    } else if (!_wizard.partSupply().isAsking()) {
        _prompt->hide();
    }
    _outcome->setEnabled(state == State::WaitingForOutcome);
    if (state != State::WaitingForOutcome) _suggestion->setText(QString());
    updateButtons();
    updateProgress();
    emit stateChanged(state);
    emit completeChanged();
}

void CollectionRunPage::updateButtons() {
    const auto campaign = _wizard.campaign();
    const bool between = _state == State::Idle || _state == State::WaitingForReset || _state == State::WaitingToStart ||
                         _state == State::Paused || _state == State::Finished;
    _start->setVisible(!_autoInsert->isChecked());
    _start->setEnabled(_state == State::WaitingToStart);
    _skip->setEnabled(campaign && (between || _state == State::Running || _state == State::WaitingForOutcome) &&
                      _state != State::Finished);
    _redo->setEnabled(campaign && between && campaign->lastCommittedId().has_value());
    _pause->setEnabled(_state != State::Finished && _state != State::Aborted);
    _pause->setText(_pause->isChecked() ? tr("Resume") : tr("Pause"));
    _abort->setEnabled(_state != State::Finished && _state != State::Aborted);
}

void CollectionRunPage::updateProgress() {
    const auto campaign = _wizard.campaign();
    if (!campaign) return;
    const snapid::cell::GuidedCampaignStatus s = campaign->status();
    _progress->setRange(0, std::max(1, s.total));
    _progress->setValue(s.committed + s.skipped);
    _progressText->setText(tr("%1 of %2 recorded · %3 skipped · %4 to go").arg(s.committed).arg(s.total).arg(s.skipped).arg(s.remaining()));
    if (s.remaining() == 0) {
        _eta->setText(tr("Done"));
    } else if (_trialsThisRun > 0) {
        const double perTrial_s = _runClock.elapsed() / 1000.0 / _trialsThisRun;
        _eta->setText(tr("About %1 left (%2 per trial so far)").arg(durationText(perTrial_s * s.remaining()), durationText(perTrial_s)));
    } else {
        const double perTrial_s = estimatedTrialSeconds(campaign->plan().procedure);
        _eta->setText(tr("About %1 left (estimated)").arg(durationText(perTrial_s * s.remaining())));
    }

    // Coverage: recorded in their state's colour, skipped crossed, the rest hollow.
    std::vector<OffsetPlaneWidget::Point> points;
    std::set<std::string> recorded;
    for (const auto& t : campaign->recordedTrials()) {
        points.push_back({t.offset.dx_mm, t.offset.dtheta_z_deg, OffsetPlaneWidget::Point::Kind::Recorded, t.state});
        recorded.insert(t.id);
    }
    const std::set<std::string> skipped = campaign->skipped();
    for (const auto& t : campaign->plan().trials) {
        if (recorded.count(t.id)) continue;
        const auto kind = skipped.count(t.id) ? OffsetPlaneWidget::Point::Kind::Skipped : OffsetPlaneWidget::Point::Kind::Planned;
        points.push_back({t.offset.dx_mm, t.offset.dtheta_z_deg, kind, {}});
    }
    _plane->setPoints(std::move(points));
}

void CollectionRunPage::showTarget(const std::optional<snapid::cell::PlannedTrial>& trial) {
    _plane->setCurrent(trial ? std::optional<OffsetPlaneWidget::Point>(
                                   {trial->offset.dx_mm, trial->offset.dtheta_z_deg, OffsetPlaneWidget::Point::Kind::Planned, {}})
                             : std::nullopt);
    _target->setText(trial ? tr("Trial %1: %2").arg(QString::fromStdString(trial->id), offsetText(trial->offset)) : QString());
    _wizard.views().showTargetOffset(trial ? std::optional<snapid::cell::PoseOffset>(trial->offset) : std::nullopt);
}

void CollectionRunPage::advance() {
    if (_state == State::Running || _state == State::Busy || _state == State::WaitingForOutcome || _state == State::Aborted) return;
    const auto campaign = _wizard.campaign();
    if (!campaign) return;
    _current = campaign->nextTrial();
    showTarget(_current);
    if (!_current) {
        setState(State::Finished, tr("Every trial is recorded or skipped. Press Next for the summary."));
        qCInfo(lcCollection).noquote() << (tr("Collection: campaign '%1' complete").arg(_wizard.datasetName()));
        return;
    }
    if (_paused) {
        setState(State::Paused, tr("Paused. Press Resume to continue with trial %1.").arg(QString::fromStdString(_current->id)));
        return;
    }
    if (isVirtualCell() && !_autoReset->isChecked() && !_resetConfirmed) {
        setState(State::WaitingForReset, tr("Reset the part before trial %1.").arg(QString::fromStdString(_current->id)));
        return;
    }
    if (!_autoInsert->isChecked()) {
        setState(State::WaitingToStart, tr("Press Insert to run trial %1.").arg(QString::fromStdString(_current->id)));
        return;
    }
    runTrial(*_current);
}

void CollectionRunPage::partIsReset() {
    if (_state != State::WaitingForReset) return;
    _resetConfirmed = true;
    setState(State::Idle);
    advance();
}

void CollectionRunPage::startInsertion() {
    if (_state != State::WaitingToStart || !_current) return;
    runTrial(*_current);
}

void CollectionRunPage::runTrial(const snapid::cell::PlannedTrial& trial) {
    CellSession& session = _wizard.context().cellSession();
    auto campaign = _wizard.campaign();
    auto holder = std::make_shared<std::optional<snapid::cell::RecordedTrial>>();
    OperatorPartSupply* supply = &_wizard.partSupply();
    CellSession* cell = &session;
    const bool virtualCell = isVirtualCell();
    const StartPoseShift shift = _wizard.startPoseShift();
    const bool queued = session.runJob(kTrialJob, [=](const snapid::cell::CellDevices& devices, const std::atomic<bool>& cancel) {
        supply->setJobCancelFlag(&cancel);
        struct ClearFlag {
            OperatorPartSupply* supply;
            ~ClearFlag() { supply->setJobCancelFlag(nullptr); }
        } clear{supply};
        cell->setDisplayedOffset(trial.offset);
        // The trial's start pose: the taught one (when taught) displaced by the trial's offset.
        TaughtStartArm taughtArm(devices.arm, shift);
        snapid::cell::RobotArm& arm = shift.isNominal() ? devices.arm : taughtArm;
        OutcomeConfirmedLater confirmedLater(devices.fixture);
        snapid::cell::CellFixture& fixture = virtualCell ? devices.fixture : confirmedLater;
        *holder = campaign->run({arm, devices.sensor, fixture, devices.phaseStarted}, trial, &cancel);
    });
    if (!queued) {
        _paused = true;
        _pause->setChecked(true);
        setState(State::Paused, tr("The cell is busy or not connected; press Resume to try again."));
        return;
    }
    _recorded = holder;
    if (!_runClock.isValid()) _runClock.start();
    _resetConfirmed = false;
    setState(State::Running, tr("Trial %1: moving to the offset start pose and inserting…").arg(QString::fromStdString(trial.id)));
}

void CollectionRunPage::onJobFinished(const QString& name, bool stopped, const QString& error) {
    if (name != kTrialJob || _state != State::Running) return;
    if (_abortAfterStop) {
        _abortAfterStop = false;
        setState(State::Aborted, tr("Aborted. The recorded trials are kept; the campaign can be resumed later."));
        return;
    }
    if (_skipAfterStop && _current) {
        _skipAfterStop = false;
        setState(State::Idle);
        skip();
        return;
    }
    if (stopped || !error.isEmpty() || !_recorded || !*_recorded) {
        _paused = true;
        _pause->setChecked(true);
        const QString why = error.isEmpty() ? tr("stopped") : error;
        qCWarning(lcCollection).noquote() << (tr("Collection: trial %1 not recorded: %2")
                                                     .arg(_current ? QString::fromStdString(_current->id) : QString(), why));
        setState(State::Paused, tr("The trial was not recorded (%1). Press Resume to run it again.").arg(why));
        return;
    }
    // The snapshot at the end of the insertion, while the part is still where the trial left it:
    // grabbed now, encoded on the pool while the operator looks at the outcome.
    _snapshotJpeg = _wizard.views().trialSnapshotJpeg();
    showOutcome();
}

void CollectionRunPage::showOutcome() {
    const auto campaign = _wizard.campaign();
    const snapid::cell::RecordedTrial& recorded = **_recorded;
    const snapid::cell::InsertionOutcome suggestion = campaign->suggestOutcome(recorded, isVirtualCell());
    _suggested = suggestion.seated;
    const bool seated = suggestion.seated.value_or(false);
    (seated ? _success : _failure)->setChecked(true);
    _note->clear();
    setState(State::WaitingForOutcome, tr("Trial %1 stopped. Confirm the outcome.").arg(QString::fromStdString(recorded.trial.id)));
    // The core's reason in the user's language where the catalogue has it (CoreMessageText).
    const QString reason = coreMessageText(suggestion.reason).toHtmlEscaped();
    _suggestion->setText(suggestion.seated ? tr("Suggested: <b>%1</b> (%2)").arg(seated ? tr("success") : tr("failure"), reason)
                                           : tr("No suggestion: %1").arg(reason));
    _confirm->setFocus();
}

void CollectionRunPage::confirmOutcome() {
    commitOutcome({}, [this] { advance(); });
}

void CollectionRunPage::recordBeforeClose(const QString& reason, std::function<void()> done) {
    // The window closes next: the trial is written, nothing further starts.
    commitOutcome(reason, [this, done = std::move(done)] {
        setPaused(true);
        done();
    });
}

void CollectionRunPage::commitOutcome(const QString& closing, std::function<void()> then) {
    if (_state != State::WaitingForOutcome || !_recorded || !*_recorded) return;
    const auto campaign = _wizard.campaign();
    const snapid::cell::RecordedTrial recorded = **_recorded;
    const bool seated = _success->isChecked();
    QString noteText = _note->text().trimmed();
    if (!closing.isEmpty()) noteText += (noteText.isEmpty() ? QString() : QStringLiteral("; ")) + tr("outcome %1").arg(closing);
    const std::string note = noteText.toStdString();
    const QFuture<std::string> jpeg = _snapshotJpeg;
    const std::optional<bool> suggested = _suggested;
    setState(State::Busy, tr("Writing trial %1…").arg(QString::fromStdString(recorded.trial.id)));
    // The commit waits for the encoding on the pool (never on the GUI thread); the page goes on
    // only once trials/<id>.jpg and dataset.json are written.
    auto trials = std::make_shared<snapid::Dataset>(); // the trials so far, copied on the pool for the browser
    runFileWork([campaign, recorded, seated, note, jpeg, suggested, trials] {
                    campaign->commit(recorded, seated, note, jpeg.isValid() ? jpeg.result() : std::string(), suggested);
                    *trials = campaign->dataset();
                },
                [this, id = recorded.trial.id, seated, trials, then = std::move(then)] {
                    ++_trialsThisRun;
                    _recorded.reset();
                    _wizard.showRecordedTrials(std::move(*trials));
                    qCInfo(lcCollection).noquote() << (
                        tr("Collection: trial %1 recorded (%2)").arg(QString::fromStdString(id), seated ? tr("success") : tr("failure")));
                    setState(State::Idle);
                    then();
                });
}

void CollectionRunPage::runFileWork(std::function<void()> work, std::function<void()> then) {
    _afterFileWork = std::move(then);
    _fileWork.setFuture(QtConcurrent::run([work = std::move(work)]() -> QString {
        try {
            work();
            return {};
        } catch (const std::exception& e) {
            return coreMessageText(e);
        }
    }));
}

void CollectionRunPage::setPaused(bool paused) {
    if (_pause->isChecked() != paused) _pause->setChecked(paused); // re-enters through toggled
    _paused = paused;
    updateButtons();
    if (!paused && (_state == State::Paused || _state == State::Idle)) {
        setState(State::Idle);
        advance();
    } else if (paused && (_state == State::WaitingToStart || _state == State::WaitingForReset || _state == State::Idle)) {
        advance(); // shows Paused
    }
}

void CollectionRunPage::skip() {
    const auto campaign = _wizard.campaign();
    if (!campaign || !_current) return;
    if (_state == State::Running) {
        _skipAfterStop = true;
        _wizard.context().cellSession().endJob();
        return;
    }
    if (_state == State::Busy || _state == State::Finished || _state == State::Aborted) return;
    const std::string id = _current->id;
    _recorded.reset(); // a trial waiting for its outcome is dropped
    setState(State::Busy, tr("Skipping trial %1…").arg(QString::fromStdString(id)));
    runFileWork([campaign, id] { campaign->skip(id); }, [this, id] {
        qCInfo(lcCollection).noquote() << (tr("Collection: trial %1 skipped").arg(QString::fromStdString(id)));
        setState(State::Idle);
        advance();
    });
}

void CollectionRunPage::redoLast() {
    const auto campaign = _wizard.campaign();
    if (!campaign || !campaign->lastCommittedId()) return;
    if (_state == State::Running || _state == State::Busy || _state == State::WaitingForOutcome) return;
    const QString id = QString::fromStdString(*campaign->lastCommittedId());
    setState(State::Busy, tr("Removing trial %1 to run it again…").arg(id));
    auto trials = std::make_shared<snapid::Dataset>();
    runFileWork([campaign, trials] {
        campaign->redoLast();
        *trials = campaign->dataset();
    }, [this, id, trials] {
        _wizard.showRecordedTrials(std::move(*trials)); // the browser drops the removed trial
        qCInfo(lcCollection).noquote() << (tr("Collection: trial %1 removed, to be run again").arg(id));
        setState(State::Idle);
        advance();
    });
}

void CollectionRunPage::abort() {
    if (_state == State::Finished || _state == State::Aborted) return;
    if (_state == State::Running) {
        _abortAfterStop = true;
        _wizard.context().cellSession().endJob();
        _wizard.partSupply().cancel();
        return;
    }
    if (_state == State::Busy) return; // a write in progress: finishes first
    _recorded.reset();
    showTarget(std::nullopt);
    setState(State::Aborted, tr("Aborted. The recorded trials are kept; the campaign can be resumed later."));
}

void CollectionRunPage::onQuestion(OperatorPartSupply::Question question, const QString& text) {
    _promptText->setText(text);
    _promptYes->setText(question == OperatorPartSupply::Question::NewPart ? tr("Done") : tr("Yes"));
    _promptNo->setVisible(question == OperatorPartSupply::Question::PartSeated);
    _prompt->show();
    _promptYes->setFocus();
}

void CollectionRunPage::onQuestionClosed() {
    if (_state != State::WaitingForReset) _prompt->hide();
}

bool CollectionRunPage::isComplete() const { return _state == State::Finished || _state == State::Aborted; }

} // namespace snapid::studio
