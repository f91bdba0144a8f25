// SPDX-License-Identifier: Apache-2.0
// The camera view: a source field (device index, stream URL or video file), Open / Close, the
// newest frame scaled to fit, a Snapshot button storing it as the current trial's trials/<id>.jpg.
#pragma once

#include "camera/CameraSource.h"

#include <QPointer>
#include <QTimer>
#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QToolButton;

namespace snapid::widgets {

class CameraFrameDisplay;
class TrialSelection;

class CameraView : public QWidget {
    Q_OBJECT
public:
    explicit CameraView(QWidget* parent = nullptr);
    ~CameraView() override;

    CameraSource* source() const { return _source; }
    /// The newest frame (null while nothing played yet).
    QImage latestFrame() const { return _source->latestFrame(); }

    /// Where Snapshot stores trials/<id>.jpg (empty: no dataset, Snapshot asks for a file).
    void setDatasetFolder(const QString& folder);
    QString datasetFolder() const { return _datasetFolder; }
    /// The shared selection: Snapshot stores the frame for its current trial.
    void setSelection(TrialSelection* selection);

    /// Opens the source field's text (as the Open button does); the outcome shows in the status.
    void openSourceText(const QString& text);
    /// Stores the newest frame as the current trial's snapshot. Returns the path written, or an
    /// empty string (the status says why: no frame, no trial, no dataset, a write error).
    QString storeSnapshotForCurrentTrial();
    /// The view as a PNG (the picture and its controls).
    bool exportImage(const QString& path);

    QLineEdit* sourceEdit() const { return _sourceEdit; }
    QPushButton* openButton() const { return _open; }
    QPushButton* closeButton() const { return _close; }
    QPushButton* snapshotButton() const { return _snapshot; }
    QCheckBox* loopBox() const { return _loop; }
    CameraFrameDisplay* frameDisplay() const { return _display; }
    QString statusText() const;

    QSize sizeHint() const override;

signals:
    /// Snapshot stored a trial's image.
    void snapshotStored(const QString& trialId, const QString& path);

protected:
    void changeEvent(QEvent* event) override;

private:
    void createControls();
    void layOutControls();
    void restoreSettings();
    void connectControls();
    void connectSource(); ///< the source's frames, state and errors to the display, status and buttons
    void retranslateUi();
    void chooseFile();
    void onSnapshotClicked();
    void updateStatus();
    void updateButtons();
    void showError(const QString& message);
    QString currentTrialId() const;

    CameraSource* _source = nullptr;
    CameraFrameDisplay* _display = nullptr;
    QLineEdit* _sourceEdit = nullptr;
    QToolButton* _browse = nullptr;
    QPushButton* _open = nullptr;
    QPushButton* _close = nullptr;
    QPushButton* _snapshot = nullptr;
    QCheckBox* _loop = nullptr;
    QLabel* _status = nullptr;
    QTimer _statusTimer;
    QString _message; // the last snapshot or error message, shown after the source's state
    QString _datasetFolder;
    QPointer<TrialSelection> _selection;
};

} // namespace snapid::widgets
