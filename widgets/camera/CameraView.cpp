// SPDX-License-Identifier: Apache-2.0
#include "camera/CameraView.h"

#include "camera/CameraFrameDisplay.h"
#include "camera/TrialSnapshotWriter.h"
#include "common/TrialSelection.h"
#include "common/ViewExport.h"

#include <QCheckBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>
#include <QVBoxLayout>

#include <exception>

namespace snapid::widgets {

namespace {
const char* kSettingsGroup = "views/camera";
constexpr int kStatusPeriod_ms = 500; // the measured rate changes slowly; no need to redraw per frame
} // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("cameraView"));
    _source = new CameraSource(this);
    _source->setObjectName(QStringLiteral("cameraSource"));
    createControls();
    layOutControls();
    restoreSettings();
    connectControls();
    connectSource();
    retranslateUi();
    updateButtons();
}

void CameraView::createControls() {
    _sourceEdit = new QLineEdit(this);
    _sourceEdit->setObjectName(QStringLiteral("cameraSourceEdit"));
    _sourceEdit->setClearButtonEnabled(true);
    _browse = new QToolButton(this);
    _browse->setObjectName(QStringLiteral("cameraBrowseButton"));
    _open = new QPushButton(this);
    _open->setObjectName(QStringLiteral("cameraOpenButton"));
    _close = new QPushButton(this);
    _close->setObjectName(QStringLiteral("cameraCloseButton"));
    _display = new CameraFrameDisplay(this);
    _loop = new QCheckBox(this);
    _loop->setObjectName(QStringLiteral("cameraLoopBox"));
    _snapshot = new QPushButton(this);
    _snapshot->setObjectName(QStringLiteral("cameraSnapshotButton"));
    _status = new QLabel(this);
    _status->setObjectName(QStringLiteral("cameraStatus"));
    _status->setWordWrap(true);
    _status->setTextInteractionFlags(Qt::TextSelectableByMouse);
}

void CameraView::layOutControls() {
    auto* sourceRow = new QHBoxLayout;
    sourceRow->addWidget(_sourceEdit, 1);
    sourceRow->addWidget(_browse);
    sourceRow->addWidget(_open);
    sourceRow->addWidget(_close);
    auto* actionRow = new QHBoxLayout;
    actionRow->addWidget(_loop);
    actionRow->addStretch(1);
    actionRow->addWidget(_snapshot);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(sourceRow);
    layout->addWidget(_display, 1);
    layout->addLayout(actionRow);
    layout->addWidget(_status);
}

void CameraView::restoreSettings() {
    QSettings settings;
    settings.beginGroup(kSettingsGroup);
    _sourceEdit->setText(settings.value(QStringLiteral("source")).toString());
    _loop->setChecked(settings.value(QStringLiteral("loopFiles"), true).toBool());
    _source->setEndOfFile(_loop->isChecked() ? CameraSource::EndOfFile::Loop : CameraSource::EndOfFile::Stop);
}

void CameraView::connectControls() {
    connect(_open, &QPushButton::clicked, this, [this] { openSourceText(_sourceEdit->text()); });
    connect(_sourceEdit, &QLineEdit::returnPressed, this, [this] { openSourceText(_sourceEdit->text()); });
    connect(_close, &QPushButton::clicked, this, [this] {
        _message.clear();
        _source->close();
    });
    connect(_browse, &QToolButton::clicked, this, &CameraView::chooseFile);
    connect(_snapshot, &QPushButton::clicked, this, &CameraView::onSnapshotClicked);
    connect(_loop, &QCheckBox::toggled, this, [this](bool loop) {
        _source->setEndOfFile(loop ? CameraSource::EndOfFile::Loop : CameraSource::EndOfFile::Stop);
        QSettings settings;
        settings.setValue(QStringLiteral("%1/loopFiles").arg(QLatin1String(kSettingsGroup)), loop);
    });
}

void CameraView::connectSource() {
    connect(_source, &CameraSource::frameArrived, _display, &CameraFrameDisplay::setFrame);
    connect(_source, &CameraSource::frameArrived, this, [this] {
        if (!_snapshot->isEnabled()) updateButtons(); // the first frame: there is something to store
    });
    connect(_source, &CameraSource::stateChanged, this, [this](CameraSource::State state) {
        if (state == CameraSource::State::Playing) {
            // Remembered once it works, so a typo is not what the next start opens.
            QSettings settings;
            settings.setValue(QStringLiteral("%1/source").arg(QLatin1String(kSettingsGroup)), _source->source().text());
            _statusTimer.start();
        } else {
            _statusTimer.stop();
        }
        updateStatus();
        updateButtons();
    });
    connect(_source, &CameraSource::errorOccurred, this, [this] { _message.clear(); updateStatus(); });
    _statusTimer.setInterval(kStatusPeriod_ms);
    connect(&_statusTimer, &QTimer::timeout, this, &CameraView::updateStatus);
}

CameraView::~CameraView() = default;

void CameraView::retranslateUi() {
    _sourceEdit->setPlaceholderText(tr("Camera index (0), stream URL or video file"));
    _sourceEdit->setToolTip(tr("A camera device index (0, 1, …), a stream URL (rtsp://, http://) or a video file"));
    _browse->setText(tr("…"));
    _browse->setToolTip(tr("Chooses a video file"));
    _open->setText(tr("&Open"));
    _open->setToolTip(tr("Opens the camera, stream or video file"));
    _close->setText(tr("Close"));
    _close->setToolTip(tr("Closes the camera (the last picture stays)"));
    _snapshot->setText(tr("Snapshot"));
    _snapshot->setToolTip(tr("Stores the picture as the current trial's snapshot (trials/<id>.jpg)"));
    _loop->setText(tr("Loop video files"));
    _loop->setToolTip(tr("Starts a video file again at its end (off: it stops on its last frame)"));
    _display->setPlaceholderText(tr("No camera open"));
    updateStatus();
}

void CameraView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslateUi();
    QWidget::changeEvent(event);
}

QSize CameraView::sizeHint() const {
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('M'));
    return {em * 34, em * 32};
}

void CameraView::setDatasetFolder(const QString& folder) {
    _datasetFolder = folder;
    updateButtons();
}

void CameraView::setSelection(TrialSelection* selection) {
    if (_selection) disconnect(_selection, nullptr, this, nullptr);
    _selection = selection;
    if (_selection) connect(_selection, &TrialSelection::currentChanged, this, &CameraView::updateButtons);
    updateButtons();
}

void CameraView::openSourceText(const QString& text) {
    _message.clear();
    const CameraSourceSpec spec = CameraSourceSpec::parse(text);
    if (spec.isValid()) _sourceEdit->setText(spec.text());
    _source->open(spec);
    updateStatus();
}

void CameraView::chooseFile() {
    const QString start = QFileInfo(_sourceEdit->text()).absolutePath();
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a video file"), start,
                                                      tr("Videos (*.avi *.mp4 *.mkv *.mov *.webm *.mjpg);;All files (*)"));
    if (!file.isEmpty()) openSourceText(file);
}

QString CameraView::currentTrialId() const {
    if (!_selection) return {};
    if (!_selection->current().isEmpty()) return _selection->current();
    const QStringList selected = _selection->selected();
    return selected.size() == 1 ? selected.first() : QString();
}

QString CameraView::storeSnapshotForCurrentTrial() {
    const QString trialId = currentTrialId();
    if (_source->latestFrame().isNull()) {
        showError(tr("No picture to store yet: open a camera first."));
        return {};
    }
    if (_datasetFolder.isEmpty()) {
        showError(tr("No dataset is open: the snapshot has nowhere to go."));
        return {};
    }
    if (trialId.isEmpty()) {
        showError(tr("No current trial: select the trial the snapshot belongs to."));
        return {};
    }
    try {
        const QString path = writeTrialSnapshot(_source->latestFrame(), _datasetFolder, trialId);
        _message = tr("Snapshot of trial %1 stored: %2").arg(trialId, path);
        updateStatus();
        emit snapshotStored(trialId, path);
        return path;
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return {};
    }
}

void CameraView::onSnapshotClicked() {
    if (!_datasetFolder.isEmpty() || _source->latestFrame().isNull()) {
        storeSnapshotForCurrentTrial();
        return;
    }
    // No dataset: the picture can still be kept as a file of the user's choice.
    const QString file = QFileDialog::getSaveFileName(this, tr("Save the camera picture"), QString(),
                                                      tr("Images (*.jpg *.png)"));
    if (file.isEmpty()) return;
    if (exportImageFile(file, _source->latestFrame())) {
        _message = tr("Picture saved: %1").arg(file);
        updateStatus();
    } else {
        showError(tr("cannot write %1").arg(file));
    }
}

bool CameraView::exportImage(const QString& path) { return exportImageFile(path, grab().toImage()); }

void CameraView::showError(const QString& message) {
    _message = message;
    updateStatus();
}

QString CameraView::statusText() const { return _status->text(); }

void CameraView::updateStatus() {
    QString text;
    const QString name = _source->source().description();
    switch (_source->state()) {
    case CameraSource::State::Closed: text = tr("Closed"); break;
    case CameraSource::State::Opening: text = tr("Opening %1…").arg(name); break;
    case CameraSource::State::Playing: {
        const QSize size = _source->frameSize();
        text = tr("%1: %2 × %3").arg(name).arg(size.width()).arg(size.height());
        if (_source->nominalFrameRate_hz() > 0.0)
            text += tr(", %1 fps").arg(_source->nominalFrameRate_hz(), 0, 'f', 1);
        if (_source->measuredFrameRate_hz() > 0.0)
            text += tr(" (measured %1 fps)").arg(_source->measuredFrameRate_hz(), 0, 'f', 1);
        break;
    }
    case CameraSource::State::Ended: text = tr("End of %1").arg(name); break;
    case CameraSource::State::Failed: text = _source->errorMessage(); break;
    }
    if (!_message.isEmpty()) text += QStringLiteral("\n") + _message;
    _status->setText(text);
}

void CameraView::updateButtons() {
    const CameraSource::State state = _source->state();
    _close->setEnabled(state == CameraSource::State::Opening || state == CameraSource::State::Playing);
    _snapshot->setEnabled(!_source->latestFrame().isNull());
}

} // namespace snapid::widgets
